id: garden-onion-far-board-3
category: single
tags: [garden-onion-far-board]
scene: ../scenes/garden.yaml
instruction: keep the onion well away from the chopping board
expect:
- all:
  - [far_from, onion, board]
