id: workshop-hammer-beside-wrench-3
category: single
tags: [workshop-hammer-beside-wrench]
scene: ../scenes/workshop.yaml
instruction: lay the hammer down alongside the wrench
expect:
- all:
  - [beside, hammer, wrench]
