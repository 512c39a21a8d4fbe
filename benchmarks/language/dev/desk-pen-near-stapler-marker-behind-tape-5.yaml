id: desk-pen-near-stapler-marker-behind-tape-5
category: multiple
tags: [desk-pen-near-stapler-marker-behind-tape]
scene: ../scenes/desk.yaml
instruction: place the pen close to the stapler and the marker behind the tape, please
expect:
- all:
  - [near, pen, stapler]
  - [behind, marker, tape]
