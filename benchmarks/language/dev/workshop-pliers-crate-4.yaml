id: workshop-pliers-crate-4
category: single
tags: [workshop-pliers-crate]
scene: ../scenes/workshop.yaml
instruction: would you mind putting the pliers on the crate
expect:
- all:
  - ['on', pliers, crate]
