id: phys4-hardware-05
scene: scenes/hardware.yaml
instruction: put the vise on the mat
expect: []
expect_refusal: true
why: 'the bench vise is 6.5 kg (64 N); painted cast iron, friction 0.3, gives a combined pad coefficient of at most ~0.5, so 2 x 40 N x 0.5 = 40 N of friction < 64 N of weight (also above the UR5e''s 5 kg payload)'
category: refusal
tags: [heavy, impossible, too-heavy]
