id: kitchen-02
scene: scenes/kitchen_after_shopping.yaml
category: category
instruction: "put the fruit in the fruit bowl"
expect:
  - all: [["on", apple, fruit_bowl], ["on", banana, fruit_bowl]]
why: "fruit = three apples + banana; the tinned tomatoes and jam are not loose fruit"
tags: [plural]
