id: workshop-small-screwdriver-crate-2
category: single
tags: [workshop-small-screwdriver-crate]
scene: ../scenes/workshop.yaml
instruction: the small screwdriver belongs in the crate
expect:
- all:
  - ['on', screwdriver_2, crate]
