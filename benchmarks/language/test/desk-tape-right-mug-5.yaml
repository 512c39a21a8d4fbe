id: desk-tape-right-mug-5
category: single
tags: [desk-tape-right-mug]
scene: ../scenes/desk.yaml
instruction: I want the sticky tape on the right side of the mug, please
expect:
- all:
  - [right_of, tape, mug]
