id: office-05
scene: scenes/home_office.yaml
category: category
instruction: "put everything you can write with in the pen tray"
expect:
  - all: [["on", pen, pen_tray], ["on", highlighter, pen_tray]]
why: "writing things = three pens + highlighter (already in the tray, stays there)"
