id: workshop-tape-measure-between-4
category: single
tags: [workshop-tape-measure-between]
scene: ../scenes/workshop.yaml
instruction: move the yellow tape measure between the hammer and the spanner
expect:
- all:
  - [between, tape_measure, hammer, wrench]
