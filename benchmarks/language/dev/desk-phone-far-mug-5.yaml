id: desk-phone-far-mug-5
category: single
tags: [desk-phone-far-mug]
scene: ../scenes/desk.yaml
instruction: could you move my phone far from the mug
expect:
- all:
  - [far_from, phone, mug]
