id: craft-05
scene: scenes/craft_table.yaml
category: comparison
instruction: "the smallest ball of yarn goes in the basket"
expect:
  - all: [["on", yarn_3, basket]]
why: "grey ball is 7 cm, the others 9 cm"
