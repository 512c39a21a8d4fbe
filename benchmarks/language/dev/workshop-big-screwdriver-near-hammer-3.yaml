id: workshop-big-screwdriver-near-hammer-3
category: single
tags: [workshop-big-screwdriver-near-hammer]
scene: ../scenes/workshop.yaml
instruction: move the yellow screwdriver close by the hammer
expect:
- all:
  - [near, screwdriver_1, hammer]
