id: breakfast-cutlery-near-plate-5
category: multiple
tags: [breakfast-cutlery-near-plate]
scene: ../scenes/breakfast.yaml
instruction: I want the utensils near the plate please
expect:
- all:
  - [near, fork, plate]
  - [near, knife, plate]
  - [near, spoon, plate]
