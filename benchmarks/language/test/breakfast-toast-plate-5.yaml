id: breakfast-toast-plate-5
category: single
tags: [breakfast-toast-plate]
scene: ../scenes/breakfast.yaml
instruction: I'd like the toast on top of the plate
expect:
- all:
  - ['on', toast, plate]
