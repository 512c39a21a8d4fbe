id: phys4-candle-03
scene: scenes/candle.yaml
instruction: put the jar candle on the board
expect:
  - all: [['on', jar_candle, board]]
why: '1.1 kg glass jar (friction 0.25), 100 mm across: heavy, slippery and near the 110 mm opening'
category: support
tags: [heavy, slippery, near-limit, support]
