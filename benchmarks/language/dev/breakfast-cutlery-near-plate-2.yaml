id: breakfast-cutlery-near-plate-2
category: multiple
tags: [breakfast-cutlery-near-plate]
scene: ../scenes/breakfast.yaml
instruction: the cutlery should be close to the plate
expect:
- all:
  - [near, fork, plate]
  - [near, knife, plate]
  - [near, spoon, plate]
