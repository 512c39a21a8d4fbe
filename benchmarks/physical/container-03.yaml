id: phys-container-03
category: container
tags: [occupied, bowl, making-room]
scene: scenes/fruit_bowls.yaml
instruction: put the apple in the blue bowl
why: the orange already in the 15 cm bowl leaves no room for an 8 cm apple beside it and fruit cannot be stacked, so the orange has to come out first
may_move: [orange]
expect:
  - all: [["on", apple, bowl_blue]]
