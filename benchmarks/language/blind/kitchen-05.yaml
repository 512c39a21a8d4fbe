id: kitchen-05
scene: scenes/kitchen_after_shopping.yaml
category: position-ref
instruction: "put the red apple at the front in the fruit bowl"
expect:
  - all: [["on", apple_2, fruit_bowl]]
why: "red apples at y 0.01 and y -0.17: the front one is apple_2"
tags: [colour]
