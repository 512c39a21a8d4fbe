id: kitchen-16
scene: scenes/kitchen_after_shopping.yaml
category: relation-ref
instruction: "put the jam between the bread and the egg box"
expect:
  - all: [[between, jam, bread, egg_box]]
tags: [between]
