id: desk-phone-beside-mug-3
category: single
tags: [desk-phone-beside-mug]
scene: ../scenes/desk.yaml
instruction: the mobile goes beside the mug
expect:
- all:
  - [beside, phone, mug]
