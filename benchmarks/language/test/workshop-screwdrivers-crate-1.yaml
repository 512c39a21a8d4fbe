id: workshop-screwdrivers-crate-1
category: single
tags: [workshop-screwdrivers-crate]
scene: ../scenes/workshop.yaml
instruction: put the screwdrivers in the crate
expect:
- all:
  - ['on', screwdriver, crate]
