id: lang4-nursery-06
scene: scenes/nursery_changing_table.yaml
instruction: "keep the powder away from the baby bottle"
expect:
  - all: [["far_from", "baby_powder", "baby_bottle"]]
category: keep-away
tags: [keep-away]
