id: lang4-craft-12
scene: scenes/craft_table.yaml
instruction: "cn u put teh blue crayon on the paper thx"
expect:
  - all: [["on", "crayon_2", "paper"]]
category: placement
tags: [text-speak, typo, colour]
