id: garden-zucchini-board-4
category: single
tags: [garden-zucchini-board]
scene: ../scenes/garden.yaml
instruction: would you mind putting the zucchini on the cutting board
expect:
- all:
  - ['on', zucchini, board]
