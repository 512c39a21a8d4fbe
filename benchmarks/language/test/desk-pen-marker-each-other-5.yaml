id: desk-pen-marker-each-other-5
category: single
tags: [desk-pen-marker-each-other]
scene: ../scenes/desk.yaml
instruction: pen and marker next to one another
expect:
- all:
  - [beside, pen, marker]
