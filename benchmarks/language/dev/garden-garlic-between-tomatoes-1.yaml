id: garden-garlic-between-tomatoes-1
category: single
tags: [garden-garlic-between-tomatoes]
scene: ../scenes/garden.yaml
instruction: put the garlic between the tomatoes
expect:
- all:
  - [between, garlic, tomato_1, tomato_2]
