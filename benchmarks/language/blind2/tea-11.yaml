id: lang2-tea-11
scene: scenes/tea_for_guests.yaml
instruction: "Could you put one of the white cups on the tray and the other one on the empty saucer, please?"
expect:
  - any:
      - [["on", cup_1, tray], ["on", cup_2, saucer_2]]
      - [["on", cup_2, tray], ["on", cup_1, saucer_2]]
category: pronoun
why: "white cups are cup_1 (on saucer_1) and cup_2; the empty saucer is saucer_2"
tags: [very-polite, tea_for_guests]
