id: workshop-small-screwdriver-crate-5
category: single
tags: [workshop-small-screwdriver-crate]
scene: ../scenes/workshop.yaml
instruction: could you drop the smaller screwdriver in the crate
expect:
- all:
  - ['on', screwdriver_2, crate]
