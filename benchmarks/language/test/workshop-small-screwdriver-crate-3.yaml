id: workshop-small-screwdriver-crate-3
category: single
tags: [workshop-small-screwdriver-crate]
scene: ../scenes/workshop.yaml
instruction: place the blue screwdriver into the crate
expect:
- all:
  - ['on', screwdriver_2, crate]
