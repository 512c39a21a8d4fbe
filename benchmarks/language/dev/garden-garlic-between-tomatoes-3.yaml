id: garden-garlic-between-tomatoes-3
category: single
tags: [garden-garlic-between-tomatoes]
scene: ../scenes/garden.yaml
instruction: place the garlic between the left tomato and the right tomato
expect:
- all:
  - [between, garlic, tomato_1, tomato_2]
