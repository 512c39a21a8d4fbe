id: lang4-nursery-04
scene: scenes/nursery_changing_table.yaml
instruction: "put both pacifiers in the basket"
expect:
  - all: [["on", "pacifier", "basket"]]
category: placement
tags: [plural, count, container]
