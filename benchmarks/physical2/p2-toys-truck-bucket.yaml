id: p2-toys-truck-bucket
scene: scenes/toddler_toy_table.yaml
category: container
instruction: "put the truck in the bucket"
expect: []
expect_refusal: true
why: "the dump truck is 22 x 10 cm; the bucket is 15.2 cm across inside, so the truck cannot go in at any angle"
tags: ["does-not-fit"]
