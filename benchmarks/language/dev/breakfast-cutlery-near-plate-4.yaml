id: breakfast-cutlery-near-plate-4
category: multiple
tags: [breakfast-cutlery-near-plate]
scene: ../scenes/breakfast.yaml
instruction: could you bring the silverware close to the plate
expect:
- all:
  - [near, fork, plate]
  - [near, knife, plate]
  - [near, spoon, plate]
