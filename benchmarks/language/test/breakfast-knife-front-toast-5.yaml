id: breakfast-knife-front-toast-5
category: single
tags: [breakfast-knife-front-toast]
scene: ../scenes/breakfast.yaml
instruction: the knife goes in front of the toast
expect:
- all:
  - [in_front_of, knife, toast]
