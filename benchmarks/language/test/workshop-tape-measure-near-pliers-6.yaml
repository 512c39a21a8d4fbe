id: workshop-tape-measure-near-pliers-6
category: single
tags: [workshop-tape-measure-near-pliers]
scene: ../scenes/workshop.yaml
instruction: the tape measure should be near the pliers
expect:
- all:
  - [near, tape_measure, pliers]
