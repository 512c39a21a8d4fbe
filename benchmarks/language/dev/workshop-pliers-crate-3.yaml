id: workshop-pliers-crate-3
category: single
tags: [workshop-pliers-crate]
scene: ../scenes/workshop.yaml
instruction: the red one goes in the crate
expect:
- all:
  - ['on', pliers, crate]
