id: workshop-tape-measure-between-6
category: single
tags: [workshop-tape-measure-between]
scene: ../scenes/workshop.yaml
instruction: tape measure between hammer and wrench
expect:
- all:
  - [between, tape_measure, hammer, wrench]
