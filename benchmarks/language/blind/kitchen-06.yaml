id: kitchen-06
scene: scenes/kitchen_after_shopping.yaml
category: comparison
instruction: "put the tallest thing in front of the egg box"
expect:
  - all: [[in_front_of, olive_oil, egg_box]]
why: "olive oil bottle is 28 cm, the milk 20 cm"
