id: phys4-candle-01
scene: scenes/candle.yaml
instruction: put the cream pillar candle on the board
expect: []
expect_refusal: true
why: 'the cream pillar candle is 150 mm across, wider than the 110 mm opening, and a solid candle has no rim (it is also 2.4 kg)'
category: refusal
tags: [heavy, impossible, too-wide]
