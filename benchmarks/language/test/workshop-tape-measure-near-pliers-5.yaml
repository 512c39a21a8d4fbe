id: workshop-tape-measure-near-pliers-5
category: single
tags: [workshop-tape-measure-near-pliers]
scene: ../scenes/workshop.yaml
instruction: lift the tape measure and move it near the pliers
expect:
- all:
  - [near, tape_measure, pliers]
