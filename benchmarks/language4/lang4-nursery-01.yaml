id: lang4-nursery-01
scene: scenes/nursery_changing_table.yaml
instruction: "put the diapers in the basket"
expect:
  - all: [["on", "diaper", "basket"]]
why: "three 13 x 9 cm diapers fit side by side in the 28 x 20 cm inside of the basket (or stacked)"
category: placement
tags: [plural, container]
