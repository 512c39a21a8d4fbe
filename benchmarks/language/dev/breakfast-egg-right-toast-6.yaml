id: breakfast-egg-right-toast-6
category: single
tags: [breakfast-egg-right-toast]
scene: ../scenes/breakfast.yaml
instruction: egg to the right of the toast please
expect:
- all:
  - [right_of, egg, toast]
