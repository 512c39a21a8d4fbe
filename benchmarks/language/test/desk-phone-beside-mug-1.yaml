id: desk-phone-beside-mug-1
category: single
tags: [desk-phone-beside-mug]
scene: ../scenes/desk.yaml
instruction: lay the cellphone down by the mug
expect:
- all:
  - [beside, phone, mug]
