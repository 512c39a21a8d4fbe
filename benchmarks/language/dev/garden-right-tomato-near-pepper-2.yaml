id: garden-right-tomato-near-pepper-2
category: single
tags: [garden-right-tomato-near-pepper]
scene: ../scenes/garden.yaml
instruction: the rightmost tomato should be close to the pepper
expect:
- all:
  - [near, tomato_2, pepper]
