id: desk-phone-far-mug-1
category: single
tags: [desk-phone-far-mug]
scene: ../scenes/desk.yaml
instruction: move the phone far away from the mug
expect:
- all:
  - [far_from, phone, mug]
