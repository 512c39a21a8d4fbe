id: lang2-tea-09
scene: scenes/tea_for_guests.yaml
instruction: "My sister is coming with her book club and she always says my cups are all over the place, so: all the cups on the tray, please."
expect:
  - all: [["on", cup_1, tray], ["on", cup_2, tray], ["on", cup_3, tray]]
category: category
why: "all three cups, including the one now on a saucer"
tags: [rambler, tea_for_guests]
