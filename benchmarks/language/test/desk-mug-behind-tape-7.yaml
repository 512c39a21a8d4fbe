id: desk-mug-behind-tape-7
category: single
tags: [desk-mug-behind-tape]
scene: ../scenes/desk.yaml
instruction: I'd like the mug to be behind the tape
expect:
- all:
  - [behind, mug, tape]
