id: breakfast-egg-right-toast-1
category: single
tags: [breakfast-egg-right-toast]
scene: ../scenes/breakfast.yaml
instruction: put the egg to the right of the toast
expect:
- all:
  - [right_of, egg, toast]
