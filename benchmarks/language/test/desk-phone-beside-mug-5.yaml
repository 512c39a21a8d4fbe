id: desk-phone-beside-mug-5
category: single
tags: [desk-phone-beside-mug]
scene: ../scenes/desk.yaml
instruction: set the phone right next to the mug, thanks
expect:
- all:
  - [beside, phone, mug]
