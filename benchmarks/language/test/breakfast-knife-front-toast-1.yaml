id: breakfast-knife-front-toast-1
category: single
tags: [breakfast-knife-front-toast]
scene: ../scenes/breakfast.yaml
instruction: grab the knife and lay it in front of the toast
expect:
- all:
  - [in_front_of, knife, toast]
