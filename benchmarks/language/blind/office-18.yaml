id: office-18
scene: scenes/home_office.yaml
category: relation-ref
instruction: "put the pen that's between the other two on the mouse pad"
expect:
  - all: [["on", pen_1, mouse_pad]]
why: "the blue pen lies between the black pen (left) and the red pen (right)"
tags: [between]
