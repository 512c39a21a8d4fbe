id: workshop-small-screwdriver-crate-1
category: single
tags: [workshop-small-screwdriver-crate]
scene: ../scenes/workshop.yaml
instruction: put the little screwdriver in the crate
expect:
- all:
  - ['on', screwdriver_2, crate]
