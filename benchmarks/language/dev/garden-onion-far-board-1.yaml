id: garden-onion-far-board-1
category: single
tags: [garden-onion-far-board]
scene: ../scenes/garden.yaml
instruction: move the onion far away from the cutting board
expect:
- all:
  - [far_from, onion, board]
