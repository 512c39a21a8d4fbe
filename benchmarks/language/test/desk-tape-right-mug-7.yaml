id: desk-tape-right-mug-7
category: single
tags: [desk-tape-right-mug]
scene: ../scenes/desk.yaml
instruction: tape to the right of the mug
expect:
- all:
  - [right_of, tape, mug]
