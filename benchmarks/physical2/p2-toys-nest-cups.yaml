id: p2-toys-nest-cups
scene: scenes/toddler_toy_table.yaml
category: container
instruction: "nest the cups inside each other"
expect:
  - all: [["on", cup_green, cup_blue], ["on", cup_yellow, cup_green]]
why: "only one nesting works: yellow (8 cm) in green (9.5 cm) in blue (11 cm); tested as circles they fit, as squares they would not; the blue cup is wider than the gripper"
tags: ["round-in-round", "nesting", "size-order"]
