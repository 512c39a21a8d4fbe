id: garden-garlic-between-tomatoes-2
category: single
tags: [garden-garlic-between-tomatoes]
scene: ../scenes/garden.yaml
instruction: the garlic goes in between the two tomatoes
expect:
- all:
  - [between, garlic, tomato_1, tomato_2]
