id: kitchen-07
scene: scenes/kitchen_after_shopping.yaml
category: comparison
instruction: "put the shorter tin next to the taller one"
expect:
  - all: [[beside, tin_2, tin_1]]
why: "beans tin 8 cm, tomato tin 11 cm; move the short one"
tags: [one-anaphora]
