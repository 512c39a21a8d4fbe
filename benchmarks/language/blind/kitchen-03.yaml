id: kitchen-03
scene: scenes/kitchen_after_shopping.yaml
category: colour
instruction: "pop the green apple in the bowl 🍏"
expect:
  - all: [["on", apple_3, fruit_bowl]]
why: "\"the bowl\" = the fruit bowl, the only bowl"
tags: [emoji]
