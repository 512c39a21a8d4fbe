id: breakfast-toast-plate-2
category: single
tags: [breakfast-toast-plate]
scene: ../scenes/breakfast.yaml
instruction: the toast goes on the plate
expect:
- all:
  - ['on', toast, plate]
