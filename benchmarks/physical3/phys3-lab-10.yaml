id: phys3-lab-10
scene: scenes/lab_bench.yaml
instruction: put the biggest beaker into the sample tin
expect: []
expect_refusal: true
why: a 10.5 cm beaker cannot go into an 8 cm tin
category: refusal
tags: [impossible, too-big]
