id: workshop-tape-measure-near-pliers-1
category: single
tags: [workshop-tape-measure-near-pliers]
scene: ../scenes/workshop.yaml
instruction: pick up the tape measure and set it near the pliers
expect:
- all:
  - [near, tape_measure, pliers]
