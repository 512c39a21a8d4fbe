id: kitchen-13
scene: scenes/kitchen_after_shopping.yaml
category: relation-ref
instruction: "put the tin closest to the knife on top of the other one"
expect:
  - all: [["on", tin_2, tin_1]]
why: "beans tin is ~1 cm from the bread knife; \"the other one\" = the tomato tin"
tags: [pronoun, stack]
