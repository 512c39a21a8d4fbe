id: breakfast-fork-knife-plate-then-beside-5
category: sequential
tags: [breakfast-fork-knife-plate-then-beside]
scene: ../scenes/breakfast.yaml
instruction: could you put the fork and the knife on the plate and then set them down
  next to it
expect:
- all:
  - ['on', fork, plate]
  - ['on', knife, plate]
- all:
  - [beside, fork, plate]
  - [beside, knife, plate]
