id: workshop-wrench-crate-then-behind-hammer-3
category: sequential
tags: [workshop-wrench-crate-then-behind-hammer]
scene: ../scenes/workshop.yaml
instruction: place the wrench on the crate and then put it behind the hammer
expect:
- all:
  - ['on', wrench, crate]
- all:
  - [behind, wrench, hammer]
