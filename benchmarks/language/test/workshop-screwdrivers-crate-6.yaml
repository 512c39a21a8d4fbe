id: workshop-screwdrivers-crate-6
category: single
tags: [workshop-screwdrivers-crate]
scene: ../scenes/workshop.yaml
instruction: I want both screwdrivers inside the crate
expect:
- all:
  - ['on', screwdriver, crate]
