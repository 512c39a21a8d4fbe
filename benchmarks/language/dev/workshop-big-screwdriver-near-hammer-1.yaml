id: workshop-big-screwdriver-near-hammer-1
category: single
tags: [workshop-big-screwdriver-near-hammer]
scene: ../scenes/workshop.yaml
instruction: put the big screwdriver near the hammer
expect:
- all:
  - [near, screwdriver_1, hammer]
