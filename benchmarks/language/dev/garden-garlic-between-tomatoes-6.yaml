id: garden-garlic-between-tomatoes-6
category: single
tags: [garden-garlic-between-tomatoes]
scene: ../scenes/garden.yaml
instruction: garlic between the tomatoes please
expect:
- all:
  - [between, garlic, tomato_1, tomato_2]
