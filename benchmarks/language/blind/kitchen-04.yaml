id: kitchen-04
scene: scenes/kitchen_after_shopping.yaml
category: relation-ref
instruction: "the red apple next to the cream cheese goes in the fruit bowl"
expect:
  - all: [["on", apple_1, fruit_bowl]]
why: "two red apples; only apple_1 is next to the cream cheese (1.5 cm vs ~13 cm)"
tags: [colour]
