id: breakfast-knife-front-toast-3
category: single
tags: [breakfast-knife-front-toast]
scene: ../scenes/breakfast.yaml
instruction: take the knife and set it down in front of the toast
expect:
- all:
  - [in_front_of, knife, toast]
