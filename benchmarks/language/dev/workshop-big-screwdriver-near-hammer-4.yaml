id: workshop-big-screwdriver-near-hammer-4
category: single
tags: [workshop-big-screwdriver-near-hammer]
scene: ../scenes/workshop.yaml
instruction: bring the longer screwdriver near the hammer
expect:
- all:
  - [near, screwdriver_1, hammer]
