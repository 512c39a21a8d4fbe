id: desk-stapler-left-tape-3
category: single
tags: [desk-stapler-left-tape]
scene: ../scenes/desk.yaml
instruction: put the stapler on the left-hand side of the tape
expect:
- all:
  - [left_of, stapler, tape]
