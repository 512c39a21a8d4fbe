id: desk-pen-marker-each-other-3
category: single
tags: [desk-pen-marker-each-other]
scene: ../scenes/desk.yaml
instruction: the pen and marker should be next to each other
expect:
- all:
  - [beside, pen, marker]
