id: office-13
scene: scenes/home_office.yaml
category: position-ref
instruction: "the leftmost pen goes in the tray"
expect:
  - all: [["on", pen_2, pen_tray]]
