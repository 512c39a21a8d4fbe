id: garden-zucchini-board-5
category: single
tags: [garden-zucchini-board]
scene: ../scenes/garden.yaml
instruction: I want the green courgette on the board please
expect:
- all:
  - ['on', zucchini, board]
