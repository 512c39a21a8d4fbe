id: lang2-tea-13
scene: scenes/tea_for_guests.yaml
instruction: "clear off the tray. just get everything off it."
expect:
  - all: [["off", teapot, tray], ["off", milk_jug, tray], ["off", sugar_bowl, tray]]
category: verb
why: "teapot, milk jug and sugar bowl must find free table space"
tags: [tired-parent, tea_for_guests]
