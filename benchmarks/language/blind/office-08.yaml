id: office-08
scene: scenes/home_office.yaml
category: pronoun
instruction: "take the highlighter out of the tray and put it beside the sticky notes"
expect:
  - all: [["off", highlighter, pen_tray], [beside, highlighter, sticky_notes]]
