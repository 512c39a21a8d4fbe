id: desk-pen-near-stapler-marker-behind-tape-2
category: multiple
tags: [desk-pen-near-stapler-marker-behind-tape]
scene: ../scenes/desk.yaml
instruction: the pen goes near the stapler and the marker behind the tape
expect:
- all:
  - [near, pen, stapler]
  - [behind, marker, tape]
