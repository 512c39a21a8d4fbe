id: lang4-nursery-08
scene: scenes/nursery_changing_table.yaml
instruction: "erm, so the yellow thing, the onesie, no wait I mean the rattle, yeah, can you pop that in the basket"
expect:
  - all: [["on", "rattle", "basket"]]
category: rambling
tags: [rambling, fillers, self-correction, pronoun]
