id: phys3-potting-8
scene: scenes/potting_bench.yaml
instruction: put the plant labels on the ball of twine
expect: []
expect_refusal: true
why: 'the twine is a ball: nothing can rest on it'
category: refusal
tags: [impossible, sphere]
