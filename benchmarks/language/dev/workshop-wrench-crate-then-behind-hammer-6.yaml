id: workshop-wrench-crate-then-behind-hammer-6
category: sequential
tags: [workshop-wrench-crate-then-behind-hammer]
scene: ../scenes/workshop.yaml
instruction: the wrench goes in the crate; once that is done, put it behind the hammer
expect:
- all:
  - ['on', wrench, crate]
- all:
  - [behind, wrench, hammer]
