id: garden-zucchini-board-6
category: single
tags: [garden-zucchini-board]
scene: ../scenes/garden.yaml
instruction: place the zucchini on top of the cutting board
expect:
- all:
  - ['on', zucchini, board]
