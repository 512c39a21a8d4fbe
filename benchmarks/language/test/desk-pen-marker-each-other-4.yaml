id: desk-pen-marker-each-other-4
category: single
tags: [desk-pen-marker-each-other]
scene: ../scenes/desk.yaml
instruction: could you move the pen and the marker beside each other
expect:
- all:
  - [beside, pen, marker]
