id: workshop-screwdrivers-crate-5
category: single
tags: [workshop-screwdrivers-crate]
scene: ../scenes/workshop.yaml
instruction: drop both of the screwdrivers in the crate
expect:
- all:
  - ['on', screwdriver, crate]
