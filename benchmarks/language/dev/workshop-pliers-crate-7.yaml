id: workshop-pliers-crate-7
category: single
tags: [workshop-pliers-crate]
scene: ../scenes/workshop.yaml
instruction: can you drop the red pliers into the crate
expect:
- all:
  - ['on', pliers, crate]
