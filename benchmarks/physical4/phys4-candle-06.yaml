id: phys4-candle-06
scene: scenes/candle.yaml
instruction: put the red pillar candle on the coaster
expect:
  - all: [['on', pillar_small, coaster]]
why: onto a 6 mm cork coaster
category: stack
tags: [stack, thin]
