id: breakfast-cutlery-near-plate-1
category: multiple
tags: [breakfast-cutlery-near-plate]
scene: ../scenes/breakfast.yaml
instruction: put the cutlery near the plate
expect:
- all:
  - [near, fork, plate]
  - [near, knife, plate]
  - [near, spoon, plate]
