id: workshop-tape-measure-between-3
category: single
tags: [workshop-tape-measure-between]
scene: ../scenes/workshop.yaml
instruction: place the tape measure in between the wrench and the hammer
expect:
- all:
  - [between, tape_measure, hammer, wrench]
