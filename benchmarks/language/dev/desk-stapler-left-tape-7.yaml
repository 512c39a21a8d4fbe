id: desk-stapler-left-tape-7
category: single
tags: [desk-stapler-left-tape]
scene: ../scenes/desk.yaml
instruction: stapler left of the tape
expect:
- all:
  - [left_of, stapler, tape]
