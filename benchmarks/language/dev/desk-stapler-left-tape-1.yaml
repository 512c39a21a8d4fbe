id: desk-stapler-left-tape-1
category: single
tags: [desk-stapler-left-tape]
scene: ../scenes/desk.yaml
instruction: shove the stapler over to the left of the tape
expect:
- all:
  - [left_of, stapler, tape]
