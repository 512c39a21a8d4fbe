id: breakfast-egg-right-toast-2
category: single
tags: [breakfast-egg-right-toast]
scene: ../scenes/breakfast.yaml
instruction: the egg should end up on the right of the toast
expect:
- all:
  - [right_of, egg, toast]
