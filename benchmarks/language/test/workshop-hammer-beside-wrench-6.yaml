id: workshop-hammer-beside-wrench-6
category: single
tags: [workshop-hammer-beside-wrench]
scene: ../scenes/workshop.yaml
instruction: move the hammer so it is beside the wrench
expect:
- all:
  - [beside, hammer, wrench]
