id: workshop-big-screwdriver-near-hammer-2
category: single
tags: [workshop-big-screwdriver-near-hammer]
scene: ../scenes/workshop.yaml
instruction: the large screwdriver should be close to the hammer
expect:
- all:
  - [near, screwdriver_1, hammer]
