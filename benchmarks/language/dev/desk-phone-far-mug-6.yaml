id: desk-phone-far-mug-6
category: single
tags: [desk-phone-far-mug]
scene: ../scenes/desk.yaml
instruction: the smartphone goes far away from the mug
expect:
- all:
  - [far_from, phone, mug]
