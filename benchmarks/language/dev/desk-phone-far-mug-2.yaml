id: desk-phone-far-mug-2
category: single
tags: [desk-phone-far-mug]
scene: ../scenes/desk.yaml
instruction: keep my cellphone far from the mug
expect:
- all:
  - [far_from, phone, mug]
