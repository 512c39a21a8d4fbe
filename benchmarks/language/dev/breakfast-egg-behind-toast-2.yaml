id: breakfast-egg-behind-toast-2
category: single
tags: [breakfast-egg-behind-toast]
scene: ../scenes/breakfast.yaml
instruction: the egg should end up behind the toast
expect:
- all:
  - [behind, egg, toast]
