id: lang4-nursery-02
scene: scenes/nursery_changing_table.yaml
instruction: "put the middle diaper on the changing pad"
expect:
  - all: [["on", "diaper_2", "changing_pad"]]
category: reference
tags: [position-reference, middle]
