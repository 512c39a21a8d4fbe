id: breakfast-egg-right-toast-4
category: single
tags: [breakfast-egg-right-toast]
scene: ../scenes/breakfast.yaml
instruction: set the egg down on the right-hand side of the toast
expect:
- all:
  - [right_of, egg, toast]
