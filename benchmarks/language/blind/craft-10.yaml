id: craft-10
scene: scenes/craft_table.yaml
category: pronoun
instruction: "Pick up the blue ball of yarn and put it in the basket, and the red one too."
expect:
  - all: [["on", yarn_2, basket], ["on", yarn_1, basket]]
why: "grey ball stays"
tags: [one-anaphora, colour]
