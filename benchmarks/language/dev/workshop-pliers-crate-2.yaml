id: workshop-pliers-crate-2
category: single
tags: [workshop-pliers-crate]
scene: ../scenes/workshop.yaml
instruction: put the pair of pliers in the crate
expect:
- all:
  - ['on', pliers, crate]
