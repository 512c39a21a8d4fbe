id: breakfast-toast-plate-3
category: single
tags: [breakfast-toast-plate]
scene: ../scenes/breakfast.yaml
instruction: pop the toast onto the plate
expect:
- all:
  - ['on', toast, plate]
