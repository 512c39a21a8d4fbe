id: desk-phone-beside-mug-4
category: single
tags: [desk-phone-beside-mug]
scene: ../scenes/desk.yaml
instruction: can you place the smartphone alongside the mug
expect:
- all:
  - [beside, phone, mug]
