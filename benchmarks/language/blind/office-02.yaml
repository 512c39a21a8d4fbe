id: office-02
scene: scenes/home_office.yaml
category: verb
instruction: "tidy the pens into the pen tray"
expect:
  - all: [["on", pen, pen_tray]]
why: "all three pens in the tray, beside the highlighter already there"
tags: [plural, container]
