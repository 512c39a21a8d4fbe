id: desk-mug-behind-tape-1
category: single
tags: [desk-mug-behind-tape]
scene: ../scenes/desk.yaml
instruction: the mug should end up behind the tape
expect:
- all:
  - [behind, mug, tape]
