id: office-01
scene: scenes/home_office.yaml
category: plain
instruction: "mouse on the mouse pad"
expect:
  - all: [["on", mouse, mouse_pad]]
tags: [terse, multi-word]
