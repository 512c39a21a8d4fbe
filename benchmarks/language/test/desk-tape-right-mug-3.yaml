id: desk-tape-right-mug-3
category: single
tags: [desk-tape-right-mug]
scene: ../scenes/desk.yaml
instruction: could you slide the tape over to the right-hand side of the mug
expect:
- all:
  - [right_of, tape, mug]
