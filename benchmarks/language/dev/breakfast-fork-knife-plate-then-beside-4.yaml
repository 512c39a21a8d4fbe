id: breakfast-fork-knife-plate-then-beside-4
category: sequential
tags: [breakfast-fork-knife-plate-then-beside]
scene: ../scenes/breakfast.yaml
instruction: put the fork and knife on the plate; once that's done, put them by the
  plate
expect:
- all:
  - ['on', fork, plate]
  - ['on', knife, plate]
- all:
  - [beside, fork, plate]
  - [beside, knife, plate]
