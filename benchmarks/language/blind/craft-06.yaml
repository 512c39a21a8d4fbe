id: craft-06
scene: scenes/craft_table.yaml
category: sequence
instruction: "first put the scissors in the basket, then put the glue stick next to them"
expect:
  - all: [["on", scissors, basket]]
  - all: [[beside, glue_stick, scissors]]
tags: [pronoun]
