id: garden-garlic-between-tomatoes-5
category: single
tags: [garden-garlic-between-tomatoes]
scene: ../scenes/garden.yaml
instruction: could you put the garlic in between the tomatoes
expect:
- all:
  - [between, garlic, tomato_1, tomato_2]
