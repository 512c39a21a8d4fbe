id: workshop-tape-measure-near-pliers-4
category: single
tags: [workshop-tape-measure-near-pliers]
scene: ../scenes/workshop.yaml
instruction: could you pick the tape measure up and drop it near the pliers
expect:
- all:
  - [near, tape_measure, pliers]
