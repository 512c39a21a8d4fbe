id: workshop-hammer-beside-wrench-4
category: single
tags: [workshop-hammer-beside-wrench]
scene: ../scenes/workshop.yaml
instruction: could you set the hammer by the spanner
expect:
- all:
  - [beside, hammer, wrench]
