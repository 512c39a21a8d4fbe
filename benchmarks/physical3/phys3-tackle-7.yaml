id: phys3-tackle-7
scene: scenes/tackle_table.yaml
instruction: put the yellow lure on the float
expect: []
expect_refusal: true
why: 'the float is a 4 cm ball: nothing can rest on it'
category: refusal
tags: [impossible, sphere]
