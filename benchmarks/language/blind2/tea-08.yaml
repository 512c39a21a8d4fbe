id: lang2-tea-08
scene: scenes/tea_for_guests.yaml
instruction: "Put the cutlery on the tray."
expect:
  - all: [["on", teaspoon_1, tray], ["on", teaspoon_2, tray]]
category: category
why: "the cutlery is the two teaspoons"
tags: [neutral, tea_for_guests]
