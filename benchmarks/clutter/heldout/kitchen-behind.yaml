id: clutter-kitchen-behind
category: dense
scene: ../scenes/kitchen.yaml
instruction: put the sponge behind the lemon
expect:
  - all: [[behind, sponge, lemon]]
