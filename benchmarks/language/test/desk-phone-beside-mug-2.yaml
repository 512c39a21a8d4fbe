id: desk-phone-beside-mug-2
category: single
tags: [desk-phone-beside-mug]
scene: ../scenes/desk.yaml
instruction: put my phone next to the mug
expect:
- all:
  - [beside, phone, mug]
