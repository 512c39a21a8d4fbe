id: breakfast-egg-behind-toast-6
category: single
tags: [breakfast-egg-behind-toast]
scene: ../scenes/breakfast.yaml
instruction: place the egg at the back of the toast
expect:
- all:
  - [behind, egg, toast]
