id: craft-03
scene: scenes/craft_table.yaml
category: category
instruction: "Could you put anything sharp in the sewing tin, please?"
expect:
  - all: [["on", scissors, sewing_tin], ["on", craft_knife, sewing_tin]]
why: "sharp = scissors and craft knife; the paintbrush is not sharp"
tags: [polite]
