id: phys-needless-03
category: needless
tags: [already-holds, container]
scene: scenes/fruit_bowls.yaml
instruction: put the orange in the blue bowl
why: the orange is already in the blue bowl
may_move: []
expect:
  - all: [["on", orange, bowl_blue]]
