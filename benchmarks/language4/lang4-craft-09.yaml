id: lang4-craft-09
scene: scenes/craft_table.yaml
instruction: "keep the scissors away from the cups"
expect:
  - all: [["far_from", "scissors", "cup"]]
category: keep-away
tags: [keep-away, plural-reference]
