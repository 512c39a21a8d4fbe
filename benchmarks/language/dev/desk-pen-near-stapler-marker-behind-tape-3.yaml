id: desk-pen-near-stapler-marker-behind-tape-3
category: multiple
tags: [desk-pen-near-stapler-marker-behind-tape]
scene: ../scenes/desk.yaml
instruction: move the pen close to the stapler, and the marker to the back of the
  tape
expect:
- all:
  - [near, pen, stapler]
  - [behind, marker, tape]
