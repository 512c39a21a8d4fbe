id: workshop-hammer-beside-wrench-2
category: single
tags: [workshop-hammer-beside-wrench]
scene: ../scenes/workshop.yaml
instruction: the hammer belongs beside the wrench
expect:
- all:
  - [beside, hammer, wrench]
