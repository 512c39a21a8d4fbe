id: desk-mug-behind-tape-3
category: single
tags: [desk-mug-behind-tape]
scene: ../scenes/desk.yaml
instruction: slide the mug over to the back of the tape
expect:
- all:
  - [behind, mug, tape]
