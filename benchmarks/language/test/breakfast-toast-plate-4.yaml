id: breakfast-toast-plate-4
category: single
tags: [breakfast-toast-plate]
scene: ../scenes/breakfast.yaml
instruction: would you mind laying the toast on the plate
expect:
- all:
  - ['on', toast, plate]
