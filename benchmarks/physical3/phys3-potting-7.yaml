id: phys3-potting-7
scene: scenes/potting_bench.yaml
instruction: put the seed packet in the big pot
expect: []
expect_refusal: true
why: 'a seed packet is 2 mm thick: the gripper cannot pick it'
category: refusal
tags: [impossible, thin]
