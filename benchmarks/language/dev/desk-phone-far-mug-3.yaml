id: desk-phone-far-mug-3
category: single
tags: [desk-phone-far-mug]
scene: ../scenes/desk.yaml
instruction: the phone should be away from the mug
expect:
- all:
  - [far_from, phone, mug]
