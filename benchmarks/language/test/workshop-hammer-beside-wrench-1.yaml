id: workshop-hammer-beside-wrench-1
category: single
tags: [workshop-hammer-beside-wrench]
scene: ../scenes/workshop.yaml
instruction: put the hammer next to the spanner
expect:
- all:
  - [beside, hammer, wrench]
