id: breakfast-egg-behind-toast-3
category: single
tags: [breakfast-egg-behind-toast]
scene: ../scenes/breakfast.yaml
instruction: can you move the egg to the back of the toast
expect:
- all:
  - [behind, egg, toast]
