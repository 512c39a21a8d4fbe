id: garden-vegetables-except-board-3
category: multiple
tags: [garden-vegetables-except-board]
scene: ../scenes/garden.yaml
instruction: every vegetable should be near the onion
expect:
- all:
  - [near, zucchini, onion]
  - [near, tomato_1, onion]
  - [near, tomato_2, onion]
  - [near, pepper, onion]
  - [near, garlic, onion]
