id: desk-pen-marker-each-other-1
category: single
tags: [desk-pen-marker-each-other]
scene: ../scenes/desk.yaml
instruction: put the pen and the marker next to each other
expect:
- all:
  - [beside, pen, marker]
