id: desk-pen-marker-each-other-2
category: single
tags: [desk-pen-marker-each-other]
scene: ../scenes/desk.yaml
instruction: place the marker and the pen side by side
expect:
- all:
  - [beside, pen, marker]
