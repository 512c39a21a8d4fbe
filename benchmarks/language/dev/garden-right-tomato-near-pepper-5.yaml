id: garden-right-tomato-near-pepper-5
category: single
tags: [garden-right-tomato-near-pepper]
scene: ../scenes/garden.yaml
instruction: could you put the right tomato close to the pepper
expect:
- all:
  - [near, tomato_2, pepper]
