id: breakfast-egg-behind-toast-1
category: single
tags: [breakfast-egg-behind-toast]
scene: ../scenes/breakfast.yaml
instruction: would you mind putting the egg behind the toast
expect:
- all:
  - [behind, egg, toast]
