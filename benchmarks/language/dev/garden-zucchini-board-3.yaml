id: garden-zucchini-board-3
category: single
tags: [garden-zucchini-board]
scene: ../scenes/garden.yaml
instruction: lay the courgette onto the chopping board
expect:
- all:
  - ['on', zucchini, board]
