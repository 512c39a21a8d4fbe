id: desk-tape-right-mug-2
category: single
tags: [desk-tape-right-mug]
scene: ../scenes/desk.yaml
instruction: the roll of tape goes on the right of the mug
expect:
- all:
  - [right_of, tape, mug]
