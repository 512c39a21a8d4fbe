id: workshop-small-screwdriver-crate-4
category: single
tags: [workshop-small-screwdriver-crate]
scene: ../scenes/workshop.yaml
instruction: move the shorter screwdriver onto the crate
expect:
- all:
  - ['on', screwdriver_2, crate]
