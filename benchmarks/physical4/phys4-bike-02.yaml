id: phys4-bike-02
scene: scenes/bike.yaml
instruction: put the water bottle in the cup
expect: []
expect_refusal: true
why: 'the bottle is 74 mm across; the cup''s inside is 69 mm (75 mm less two 3 mm walls): it would not fit'
category: refusal
tags: [container, impossible, wont-fit]
