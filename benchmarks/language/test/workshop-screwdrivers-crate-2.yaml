id: workshop-screwdrivers-crate-2
category: single
tags: [workshop-screwdrivers-crate]
scene: ../scenes/workshop.yaml
instruction: put both screwdrivers into the crate
expect:
- all:
  - ['on', screwdriver, crate]
