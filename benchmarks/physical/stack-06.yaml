id: phys-stack-06
category: stack
tags: [refusal, unstable, stated-order]
scene: scenes/blocks.yaml
instruction: put the big block on top of the small block
expect_refusal: true
why: an 8 cm block on a 4 cm block overhangs by 2 cm on every side and rests on a quarter of its base; it would not stay up
expect: []
