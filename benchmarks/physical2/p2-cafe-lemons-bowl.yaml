id: p2-cafe-lemons-bowl
scene: scenes/cafe_counter.yaml
category: container
instruction: "put both lemons in the glass bowl"
expect:
  - all: [["on", lemon, bowl]]
tags: ["several", "round-in-round"]
