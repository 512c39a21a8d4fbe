id: desk-stapler-left-tape-2
category: single
tags: [desk-stapler-left-tape]
scene: ../scenes/desk.yaml
instruction: the stapler belongs to the left of the tape
expect:
- all:
  - [left_of, stapler, tape]
