id: kitchen-08
scene: scenes/kitchen_after_shopping.yaml
category: sequence
instruction: "put the tins together, then put the jam next to them"
expect:
  - all: [[together, tin_1, tin_2]]
  - all: [[beside, jam, tin_1], [beside, jam, tin_2]]
why: "\"them\" = both tins, so the jam is next to each"
tags: [pronoun]
