id: breakfast-knife-front-toast-2
category: single
tags: [breakfast-knife-front-toast]
scene: ../scenes/breakfast.yaml
instruction: pick up the knife and put it in front of the toast
expect:
- all:
  - [in_front_of, knife, toast]
