id: garden-onion-far-board-5
category: single
tags: [garden-onion-far-board]
scene: ../scenes/garden.yaml
instruction: could you move the onion far from the cutting board
expect:
- all:
  - [far_from, onion, board]
