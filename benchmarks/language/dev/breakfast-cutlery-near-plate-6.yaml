id: breakfast-cutlery-near-plate-6
category: multiple
tags: [breakfast-cutlery-near-plate]
scene: ../scenes/breakfast.yaml
instruction: put the fork, the knife and the spoon near the plate
expect:
- all:
  - [near, fork, plate]
  - [near, knife, plate]
  - [near, spoon, plate]
