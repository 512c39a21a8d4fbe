id: p2-cafe-fork-by-mug
scene: scenes/cafe_counter.yaml
category: tight
instruction: "put the fork next to the white mug"
expect:
  - all: [[beside, fork, mug_white]]
why: "the fork lies between the knife and the spoon, 2.3-2.8 cm from each; it can be picked without moving them"
tags: ["cutlery", "close-neighbours"]
