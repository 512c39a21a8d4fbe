id: lang4-nursery-13
scene: scenes/nursery_changing_table.yaml
instruction: "put the cream and the powder in the basket, please"
expect:
  - all: [["on", "diaper_cream", "basket"], ["on", "baby_powder", "basket"]]
category: placement
tags: [polite, plural, conjunction, container]
