id: garden-vegetables-except-board-5
category: multiple
tags: [garden-vegetables-except-board]
scene: ../scenes/garden.yaml
instruction: put everything except the cutting board near the onion
expect:
- all:
  - [near, zucchini, onion]
  - [near, tomato_1, onion]
  - [near, tomato_2, onion]
  - [near, pepper, onion]
  - [near, garlic, onion]
