id: lang4-craft-01
scene: scenes/craft_table.yaml
instruction: "put all the crayons on the tray"
expect:
  - all: [["on", "crayon", "tray"]]
why: "crayon_2 is already on the tray; crayon_1 (on the paper) and crayon_3 must join it"
category: placement
tags: [plural, all-of-label, terse]
