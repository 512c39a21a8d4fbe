id: desk-stapler-left-tape-6
category: single
tags: [desk-stapler-left-tape]
scene: ../scenes/desk.yaml
instruction: could the stapler go to the left of the tape
expect:
- all:
  - [left_of, stapler, tape]
