id: breakfast-egg-behind-toast-5
category: single
tags: [breakfast-egg-behind-toast]
scene: ../scenes/breakfast.yaml
instruction: egg behind the toast
expect:
- all:
  - [behind, egg, toast]
