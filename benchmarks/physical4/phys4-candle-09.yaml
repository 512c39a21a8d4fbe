id: phys4-candle-09
scene: scenes/candle.yaml
instruction: put the ball candle into the gift box
expect:
  - all: [['on', ball_candle, gift_box]]
why: a sphere can roll when released; it must go down inside the walls
category: container
tags: [container, round]
