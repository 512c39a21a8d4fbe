id: lang4-nursery-10
scene: scenes/nursery_changing_table.yaml
instruction: "move the diaper on the rihgt next to the basket"
expect:
  - all: [["beside", "diaper_3", "basket"]]
category: reference
tags: [position-reference, typo]
