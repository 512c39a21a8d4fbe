id: kitchen-12
scene: scenes/kitchen_after_shopping.yaml
category: category
instruction: "put the apples together"
expect:
  - all: [[together, apple]]
why: "all three apples, red and green"
tags: [plural, verb]
