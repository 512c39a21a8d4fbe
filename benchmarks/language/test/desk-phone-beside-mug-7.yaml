id: desk-phone-beside-mug-7
category: single
tags: [desk-phone-beside-mug]
scene: ../scenes/desk.yaml
instruction: would you mind putting the black phone next to the mug
expect:
- all:
  - [beside, phone, mug]
