id: desk-stapler-left-tape-5
category: single
tags: [desk-stapler-left-tape]
scene: ../scenes/desk.yaml
instruction: get the stapler to the left side of the tape please
expect:
- all:
  - [left_of, stapler, tape]
