id: breakfast-knife-front-toast-4
category: single
tags: [breakfast-knife-front-toast]
scene: ../scenes/breakfast.yaml
instruction: could you pick the knife up and place it in front of the toast
expect:
- all:
  - [in_front_of, knife, toast]
