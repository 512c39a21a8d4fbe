id: lang2-tea-14
scene: scenes/tea_for_guests.yaml
instruction: "Put the blue cup on the empty saucer, then put the gold spoon next to it, and finally put the muffin on the tray."
expect:
  - all: [["on", cup_3, saucer_2]]
  - all: [[beside, teaspoon_2, cup_3]]
  - all: [["on", muffin, tray]]
category: sequence
why: "'it' = the blue cup"
tags: [neutral, tea_for_guests]
