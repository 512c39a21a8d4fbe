id: p2-cafe-receipt-jar
scene: scenes/cafe_counter.yaml
category: flat
instruction: "put the receipt in the tip jar"
expect: []
expect_refusal: true
why: "the receipt is a 1 mm slip of paper lying on the tray; the gripper cannot pick it up"
tags: ["unpickable", "thin"]
