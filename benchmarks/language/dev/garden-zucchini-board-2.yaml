id: garden-zucchini-board-2
category: single
tags: [garden-zucchini-board]
scene: ../scenes/garden.yaml
instruction: the zucchini goes on the board
expect:
- all:
  - ['on', zucchini, board]
