id: workshop-tape-measure-between-5
category: single
tags: [workshop-tape-measure-between]
scene: ../scenes/workshop.yaml
instruction: could you put the tape measure between the hammer and the wrench please
expect:
- all:
  - [between, tape_measure, hammer, wrench]
