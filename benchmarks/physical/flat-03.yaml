id: phys-flat-03
category: flat
tags: [refusal, not-graspable, card]
scene: scenes/study_desk.yaml
instruction: take the card off the book
expect_refusal: true
why: a 1 mm business card is far too thin for a grasp from above
expect: []
