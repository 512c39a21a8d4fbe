id: lang4-nursery-07
scene: scenes/nursery_changing_table.yaml
instruction: "put the cream between the pink pacifier and the rattle"
expect:
  - all: [["between", "diaper_cream", "pacifier_2", "rattle"]]
category: placement
tags: [between, colour]
