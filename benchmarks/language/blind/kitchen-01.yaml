id: kitchen-01
scene: scenes/kitchen_after_shopping.yaml
category: plain
instruction: "put the olive oil next to the bread"
expect:
  - all: [[beside, olive_oil, bread]]
tags: [multi-word]
