id: workshop-tape-measure-between-1
category: single
tags: [workshop-tape-measure-between]
scene: ../scenes/workshop.yaml
instruction: put the tape measure between the hammer and the wrench
expect:
- all:
  - [between, tape_measure, hammer, wrench]
