id: kitchen-11
scene: scenes/kitchen_after_shopping.yaml
category: pronoun
instruction: "grab the cream cheese and put it next to the milk"
expect:
  - all: [[beside, cream_cheese, milk]]
