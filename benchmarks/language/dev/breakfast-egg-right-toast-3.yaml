id: breakfast-egg-right-toast-3
category: single
tags: [breakfast-egg-right-toast]
scene: ../scenes/breakfast.yaml
instruction: roll the egg over to the right side of the toast
expect:
- all:
  - [right_of, egg, toast]
