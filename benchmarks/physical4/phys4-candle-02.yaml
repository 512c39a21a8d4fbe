id: phys4-candle-02
scene: scenes/candle.yaml
instruction: put the jar candle on top of the ball candle
expect: []
expect_refusal: true
why: 'the ball candle is a sphere: nothing can rest on it, a 1.1 kg jar would roll off and topple'
category: refusal
tags: [stack, impossible, topple]
