id: workshop-small-screwdriver-crate-6
category: single
tags: [workshop-small-screwdriver-crate]
scene: ../scenes/workshop.yaml
instruction: I want the small screwdriver inside the crate
expect:
- all:
  - ['on', screwdriver_2, crate]
