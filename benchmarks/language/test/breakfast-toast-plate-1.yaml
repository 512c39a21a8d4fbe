id: breakfast-toast-plate-1
category: single
tags: [breakfast-toast-plate]
scene: ../scenes/breakfast.yaml
instruction: put the slice of toast on the plate
expect:
- all:
  - ['on', toast, plate]
