id: p2-cafe-spoon-between-mugs
scene: scenes/cafe_counter.yaml
category: tight
instruction: "lay the spoon between the two mugs"
expect:
  - all: [[between, spoon, mug_white, mug_blue]]
why: "the spoon sits between the fork and the tongs; the mugs are only 5.5 cm apart, so it fits lengthwise between them or just behind the line joining them"
tags: ["cutlery", "close-neighbours", "tight-place"]
