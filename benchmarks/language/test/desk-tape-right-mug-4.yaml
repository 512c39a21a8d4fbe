id: desk-tape-right-mug-4
category: single
tags: [desk-tape-right-mug]
scene: ../scenes/desk.yaml
instruction: the grey tape should end up right of the mug
expect:
- all:
  - [right_of, tape, mug]
