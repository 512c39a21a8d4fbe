id: desk-stapler-left-tape-4
category: single
tags: [desk-stapler-left-tape]
scene: ../scenes/desk.yaml
instruction: please move the stapler so it sits left of the tape
expect:
- all:
  - [left_of, stapler, tape]
