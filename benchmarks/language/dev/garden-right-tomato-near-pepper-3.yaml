id: garden-right-tomato-near-pepper-3
category: single
tags: [garden-right-tomato-near-pepper]
scene: ../scenes/garden.yaml
instruction: move the tomato on the right close to the pepper
expect:
- all:
  - [near, tomato_2, pepper]
