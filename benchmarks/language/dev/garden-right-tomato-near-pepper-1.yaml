id: garden-right-tomato-near-pepper-1
category: single
tags: [garden-right-tomato-near-pepper]
scene: ../scenes/garden.yaml
instruction: put the right tomato near the pepper
expect:
- all:
  - [near, tomato_2, pepper]
