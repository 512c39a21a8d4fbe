id: desk-tape-right-mug-1
category: single
tags: [desk-tape-right-mug]
scene: ../scenes/desk.yaml
instruction: put the tape to the right of the mug
expect:
- all:
  - [right_of, tape, mug]
