id: lang4-nursery-09
scene: scenes/nursery_changing_table.yaml
instruction: "first clear the changing pad, then put the wipes on it"
expect:
  - all: [["off", "onesie", "changing_pad"], ["off", "pacifier_1", "changing_pad"]]
  - all: [["on", "wipes", "changing_pad"]]
category: sequence
tags: [sequence, clear, pronoun]
