id: phys3-hotel-8
scene: scenes/hotel_desk.yaml
instruction: put the key card on the notepad
expect: []
expect_refusal: true
why: 'the key card is under 1 mm thick: the gripper cannot pick it'
category: refusal
tags: [impossible, thin]
