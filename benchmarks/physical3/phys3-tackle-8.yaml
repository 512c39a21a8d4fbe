id: phys3-tackle-8
scene: scenes/tackle_table.yaml
instruction: put the silver lure in the red hook tin
expect: []
expect_refusal: true
why: an 8 cm lure does not fit a 7 cm tin in any direction
category: refusal
tags: [impossible, too-big]
