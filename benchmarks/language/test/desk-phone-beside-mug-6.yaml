id: desk-phone-beside-mug-6
category: single
tags: [desk-phone-beside-mug]
scene: ../scenes/desk.yaml
instruction: I want my phone beside the coffee mug
expect:
- all:
  - [beside, phone, mug]
