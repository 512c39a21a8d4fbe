id: breakfast-knife-front-toast-6
category: single
tags: [breakfast-knife-front-toast]
scene: ../scenes/breakfast.yaml
instruction: I'd like the knife in front of the toast
expect:
- all:
  - [in_front_of, knife, toast]
