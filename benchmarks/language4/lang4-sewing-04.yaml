id: lang4-sewing-04
scene: scenes/sewing_table.yaml
instruction: "take the chalk off the fabric, then put it next to the thimble"
expect:
  - all: [["off", "chalk", "fabric_2"]]
  - all: [["beside", "chalk", "thimble"]]
why: "\"the fabric\" is the one the chalk lies on (the blue one)"
category: sequence
tags: [sequence, take-off, pronoun]
