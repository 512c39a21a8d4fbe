id: garden-right-tomato-near-pepper-6
category: single
tags: [garden-right-tomato-near-pepper]
scene: ../scenes/garden.yaml
instruction: the right tomato goes near the pepper
expect:
- all:
  - [near, tomato_2, pepper]
