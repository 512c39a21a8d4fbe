id: garden-onion-far-board-6
category: single
tags: [garden-onion-far-board]
scene: ../scenes/garden.yaml
instruction: the onion goes far away from the board
expect:
- all:
  - [far_from, onion, board]
