id: kitchen-09
scene: scenes/kitchen_after_shopping.yaml
category: verb
instruction: "stack the two tins"
expect:
  - any:
      - [["on", tin_2, tin_1]]
      - [["on", tin_1, tin_2]]
why: "either order is a stack"
tags: [stack, count]
