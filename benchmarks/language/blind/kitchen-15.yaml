id: kitchen-15
scene: scenes/kitchen_after_shopping.yaml
category: plain
instruction: "Would you mind putting the jam behind the cream cheese?"
expect:
  - all: [[behind, jam, cream_cheese]]
tags: [polite, multi-word]
