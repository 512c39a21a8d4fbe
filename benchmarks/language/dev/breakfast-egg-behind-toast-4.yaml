id: breakfast-egg-behind-toast-4
category: single
tags: [breakfast-egg-behind-toast]
scene: ../scenes/breakfast.yaml
instruction: I want the egg behind the toast, please
expect:
- all:
  - [behind, egg, toast]
