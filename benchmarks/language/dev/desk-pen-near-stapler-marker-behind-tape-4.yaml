id: desk-pen-near-stapler-marker-behind-tape-4
category: multiple
tags: [desk-pen-near-stapler-marker-behind-tape]
scene: ../scenes/desk.yaml
instruction: I want the blue pen near the stapler and the red marker behind the tape
expect:
- all:
  - [near, pen, stapler]
  - [behind, marker, tape]
