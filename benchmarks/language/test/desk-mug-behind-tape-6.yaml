id: desk-mug-behind-tape-6
category: single
tags: [desk-mug-behind-tape]
scene: ../scenes/desk.yaml
instruction: place the white mug at the back of the tape
expect:
- all:
  - [behind, mug, tape]
