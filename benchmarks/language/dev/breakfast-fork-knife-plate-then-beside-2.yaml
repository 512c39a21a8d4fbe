id: breakfast-fork-knife-plate-then-beside-2
category: sequential
tags: [breakfast-fork-knife-plate-then-beside]
scene: ../scenes/breakfast.yaml
instruction: first place the knife and fork onto the plate, then put them beside it
expect:
- all:
  - ['on', fork, plate]
  - ['on', knife, plate]
- all:
  - [beside, fork, plate]
  - [beside, knife, plate]
