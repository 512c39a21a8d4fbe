id: desk-pen-near-stapler-marker-behind-tape-6
category: multiple
tags: [desk-pen-near-stapler-marker-behind-tape]
scene: ../scenes/desk.yaml
instruction: pen near the stapler and marker behind the tape
expect:
- all:
  - [near, pen, stapler]
  - [behind, marker, tape]
