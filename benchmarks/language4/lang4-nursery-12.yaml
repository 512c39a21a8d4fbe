id: lang4-nursery-12
scene: scenes/nursery_changing_table.yaml
instruction: "stack all the diapers on top of the left one"
expect:
  - any:
      - [["on", "diaper_2", "diaper_1"], ["on", "diaper_3", "diaper_2"]]
      - [["on", "diaper_3", "diaper_1"], ["on", "diaper_2", "diaper_3"]]
why: "two diapers cannot both lie directly on one without overlapping, so a tower of three on the left one, in either order"
category: stacking
tags: [stacking, position-reference, pronoun]
