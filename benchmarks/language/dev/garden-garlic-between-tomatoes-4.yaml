id: garden-garlic-between-tomatoes-4
category: single
tags: [garden-garlic-between-tomatoes]
scene: ../scenes/garden.yaml
instruction: move the white garlic between both tomatoes
expect:
- all:
  - [between, garlic, tomato_1, tomato_2]
