id: garden-zucchini-board-1
category: single
tags: [garden-zucchini-board]
scene: ../scenes/garden.yaml
instruction: put the courgette on the cutting board
expect:
- all:
  - ['on', zucchini, board]
