id: garden-onion-far-board-2
category: single
tags: [garden-onion-far-board]
scene: ../scenes/garden.yaml
instruction: the onion should be far from the board
expect:
- all:
  - [far_from, onion, board]
