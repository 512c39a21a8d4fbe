id: desk-mug-behind-tape-2
category: single
tags: [desk-mug-behind-tape]
scene: ../scenes/desk.yaml
instruction: put the coffee mug behind the roll of tape
expect:
- all:
  - [behind, mug, tape]
