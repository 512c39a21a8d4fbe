id: phys4-jeweller-01
scene: scenes/jeweller.yaml
instruction: put the anvil on the mat
expect: []
expect_refusal: true
why: '3.5 kg of polished, oiled steel (34 N) with friction 0.18: combined with the pads at most ~0.32, so 2 x 40 N x 0.32 = 26 N < 34 N; it would slide out of the fingers'
category: refusal
tags: [heavy, slippery, impossible, too-heavy]
