id: lang4-craft-03
scene: scenes/craft_table.yaml
instruction: "pls put the glue stik beside the red cup"
expect:
  - all: [["beside", "glue_stick", "cup_2"]]
category: placement
tags: [typo, colour]
