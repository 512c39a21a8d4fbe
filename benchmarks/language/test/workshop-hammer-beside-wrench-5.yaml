id: workshop-hammer-beside-wrench-5
category: single
tags: [workshop-hammer-beside-wrench]
scene: ../scenes/workshop.yaml
instruction: I want the hammer next to the wrench
expect:
- all:
  - [beside, hammer, wrench]
