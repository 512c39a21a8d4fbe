id: breakfast-egg-right-toast-5
category: single
tags: [breakfast-egg-right-toast]
scene: ../scenes/breakfast.yaml
instruction: could you move the egg right of the toast
expect:
- all:
  - [right_of, egg, toast]
