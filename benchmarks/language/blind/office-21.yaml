id: office-21
scene: scenes/home_office.yaml
category: refusal
instruction: "put the laptop in the pen tray"
expect: []
expect_refusal: true
why: "the 32x22 cm laptop does not fit into a 24x9 cm tray and is too wide for the gripper"
tags: [impossible]
