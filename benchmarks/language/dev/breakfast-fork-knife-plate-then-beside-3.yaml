id: breakfast-fork-knife-plate-then-beside-3
category: sequential
tags: [breakfast-fork-knife-plate-then-beside]
scene: ../scenes/breakfast.yaml
instruction: the fork and the knife go on the plate and after that next to the plate
expect:
- all:
  - ['on', fork, plate]
  - ['on', knife, plate]
- all:
  - [beside, fork, plate]
  - [beside, knife, plate]
