id: craft-04
scene: scenes/craft_table.yaml
category: colour
instruction: "put the grey ball of yarn next to the red one"
expect:
  - all: [[beside, yarn_3, yarn_1]]
tags: [one-anaphora]
