id: lang2-tea-07
scene: scenes/tea_for_guests.yaml
instruction: "put the blue cup on the tray next to the teapot!"
expect:
  - all: [["on", cup_3, tray], [beside, cup_3, teapot]]
category: colour
tags: [child, tea_for_guests]
