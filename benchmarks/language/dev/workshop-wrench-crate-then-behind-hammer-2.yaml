id: workshop-wrench-crate-then-behind-hammer-2
category: sequential
tags: [workshop-wrench-crate-then-behind-hammer]
scene: ../scenes/workshop.yaml
instruction: first the wrench goes into the crate, then behind the hammer
expect:
- all:
  - ['on', wrench, crate]
- all:
  - [behind, wrench, hammer]
