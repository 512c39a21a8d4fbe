id: p2-toys-bucket-by-truck
scene: scenes/toddler_toy_table.yaml
category: container
instruction: "move the bucket next to the truck"
expect:
  - all: [[beside, toy_bucket, dump_truck]]
why: "the bucket (16 cm) is wider than the gripper and is picked by its rim; a free spot exists just behind the truck"
tags: ["wide-container", "rim-grasp"]
