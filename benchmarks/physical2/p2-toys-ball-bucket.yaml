id: p2-toys-ball-bucket
scene: scenes/toddler_toy_table.yaml
category: container
instruction: "put the ball in the bucket"
expect:
  - all: [["on", ball, toy_bucket]]
tags: ["round-in-round"]
