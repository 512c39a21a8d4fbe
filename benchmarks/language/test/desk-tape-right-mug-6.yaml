id: desk-tape-right-mug-6
category: single
tags: [desk-tape-right-mug]
scene: ../scenes/desk.yaml
instruction: would you mind moving the tape to the right of the coffee mug
expect:
- all:
  - [right_of, tape, mug]
