id: workshop-screwdrivers-crate-4
category: single
tags: [workshop-screwdrivers-crate]
scene: ../scenes/workshop.yaml
instruction: could you put the screwdrivers on the crate please
expect:
- all:
  - ['on', screwdriver, crate]
