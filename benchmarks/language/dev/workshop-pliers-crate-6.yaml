id: workshop-pliers-crate-6
category: single
tags: [workshop-pliers-crate]
scene: ../scenes/workshop.yaml
instruction: I want the pliers in the crate
expect:
- all:
  - ['on', pliers, crate]
