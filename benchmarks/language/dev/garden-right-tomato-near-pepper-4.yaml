id: garden-right-tomato-near-pepper-4
category: single
tags: [garden-right-tomato-near-pepper]
scene: ../scenes/garden.yaml
instruction: bring the right-hand tomato near the orange pepper
expect:
- all:
  - [near, tomato_2, pepper]
