id: workshop-pliers-crate-5
category: single
tags: [workshop-pliers-crate]
scene: ../scenes/workshop.yaml
instruction: stick the pliers in the crate please
expect:
- all:
  - ['on', pliers, crate]
