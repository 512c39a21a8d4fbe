id: workshop-big-screwdriver-near-hammer-5
category: single
tags: [workshop-big-screwdriver-near-hammer]
scene: ../scenes/workshop.yaml
instruction: can you set the bigger screwdriver down near the hammer
expect:
- all:
  - [near, screwdriver_1, hammer]
