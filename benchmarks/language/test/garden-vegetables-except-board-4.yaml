id: garden-vegetables-except-board-4
category: multiple
tags: [garden-vegetables-except-board]
scene: ../scenes/garden.yaml
instruction: could you bring all the veg close to the onion
expect:
- all:
  - [near, zucchini, onion]
  - [near, tomato_1, onion]
  - [near, tomato_2, onion]
  - [near, pepper, onion]
  - [near, garlic, onion]
