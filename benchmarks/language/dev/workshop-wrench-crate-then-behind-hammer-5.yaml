id: workshop-wrench-crate-then-behind-hammer-5
category: sequential
tags: [workshop-wrench-crate-then-behind-hammer]
scene: ../scenes/workshop.yaml
instruction: can you put the spanner in the crate and after that place it behind the
  hammer
expect:
- all:
  - ['on', wrench, crate]
- all:
  - [behind, wrench, hammer]
