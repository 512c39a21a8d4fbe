id: desk-mug-behind-tape-4
category: single
tags: [desk-mug-behind-tape]
scene: ../scenes/desk.yaml
instruction: can you set the mug down behind the tape
expect:
- all:
  - [behind, mug, tape]
