id: phys4-candle-08
scene: scenes/candle.yaml
instruction: clear the board
expect:
  - all: [['off', tealight_1, board], ['off', tealight_2, board], ['off', tealight_3, board], ['off', pillar_small, board]]
category: clear
tags: [clear, tight]
