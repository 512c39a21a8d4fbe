id: garden-onion-far-board-4
category: single
tags: [garden-onion-far-board]
scene: ../scenes/garden.yaml
instruction: put the onion a long way from the board
expect:
- all:
  - [far_from, onion, board]
