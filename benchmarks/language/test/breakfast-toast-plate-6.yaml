id: breakfast-toast-plate-6
category: single
tags: [breakfast-toast-plate]
scene: ../scenes/breakfast.yaml
instruction: can you put the piece of toast on the plate
expect:
- all:
  - ['on', toast, plate]
