id: workshop-wrench-crate-then-behind-hammer-4
category: sequential
tags: [workshop-wrench-crate-then-behind-hammer]
scene: ../scenes/workshop.yaml
instruction: put the wrench into the crate. after that, move it behind the hammer
expect:
- all:
  - ['on', wrench, crate]
- all:
  - [behind, wrench, hammer]
