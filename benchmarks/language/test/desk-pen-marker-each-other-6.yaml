id: desk-pen-marker-each-other-6
category: single
tags: [desk-pen-marker-each-other]
scene: ../scenes/desk.yaml
instruction: I'd like the pen and the marker side by side
expect:
- all:
  - [beside, pen, marker]
