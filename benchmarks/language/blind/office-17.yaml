id: office-17
scene: scenes/home_office.yaml
category: sequence
instruction: "take the highlighter out of the tray, then put the blue pen in it"
expect:
  - all: [["off", highlighter, pen_tray]]
  - all: [["on", pen_1, pen_tray]]
why: "\"it\" = the tray (the highlighter is gone from it)"
tags: [pronoun]
