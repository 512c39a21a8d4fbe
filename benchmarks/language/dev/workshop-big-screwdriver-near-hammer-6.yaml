id: workshop-big-screwdriver-near-hammer-6
category: single
tags: [workshop-big-screwdriver-near-hammer]
scene: ../scenes/workshop.yaml
instruction: the big screwdriver goes close to the hammer
expect:
- all:
  - [near, screwdriver_1, hammer]
