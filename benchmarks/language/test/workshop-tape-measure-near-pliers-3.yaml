id: workshop-tape-measure-near-pliers-3
category: single
tags: [workshop-tape-measure-near-pliers]
scene: ../scenes/workshop.yaml
instruction: take the measuring tape and place it near the pliers
expect:
- all:
  - [near, tape_measure, pliers]
