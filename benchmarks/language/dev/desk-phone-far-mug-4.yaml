id: desk-phone-far-mug-4
category: single
tags: [desk-phone-far-mug]
scene: ../scenes/desk.yaml
instruction: put the mobile phone a long way from the coffee mug
expect:
- all:
  - [far_from, phone, mug]
