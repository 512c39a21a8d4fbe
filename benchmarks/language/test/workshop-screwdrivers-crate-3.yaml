id: workshop-screwdrivers-crate-3
category: single
tags: [workshop-screwdrivers-crate]
scene: ../scenes/workshop.yaml
instruction: the two screwdrivers go in the crate
expect:
- all:
  - ['on', screwdriver, crate]
