id: breakfast-fork-knife-plate-then-beside-1
category: sequential
tags: [breakfast-fork-knife-plate-then-beside]
scene: ../scenes/breakfast.yaml
instruction: put the fork and the knife on the plate, then move them next to the plate
expect:
- all:
  - ['on', fork, plate]
  - ['on', knife, plate]
- all:
  - [beside, fork, plate]
  - [beside, knife, plate]
