id: workshop-tape-measure-between-2
category: single
tags: [workshop-tape-measure-between]
scene: ../scenes/workshop.yaml
instruction: the tape measure should go in between the hammer and the wrench
expect:
- all:
  - [between, tape_measure, hammer, wrench]
