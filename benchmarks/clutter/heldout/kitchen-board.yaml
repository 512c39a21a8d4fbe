id: clutter-kitchen-board
category: dense
scene: ../scenes/kitchen.yaml
instruction: put the sponge on the cutting board
expect:
  - all: [["on", sponge, board]]
