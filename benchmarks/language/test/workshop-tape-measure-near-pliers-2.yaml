id: workshop-tape-measure-near-pliers-2
category: single
tags: [workshop-tape-measure-near-pliers]
scene: ../scenes/workshop.yaml
instruction: grab the tape measure and put it close to the pliers
expect:
- all:
  - [near, tape_measure, pliers]
