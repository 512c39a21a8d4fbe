id: workshop-pliers-crate-1
category: single
tags: [workshop-pliers-crate]
scene: ../scenes/workshop.yaml
instruction: pop the pliers into the crate
expect:
- all:
  - ['on', pliers, crate]
