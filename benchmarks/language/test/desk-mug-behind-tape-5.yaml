id: desk-mug-behind-tape-5
category: single
tags: [desk-mug-behind-tape]
scene: ../scenes/desk.yaml
instruction: mug behind tape
expect:
- all:
  - [behind, mug, tape]
