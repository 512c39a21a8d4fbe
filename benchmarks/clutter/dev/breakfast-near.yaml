id: clutter-breakfast-near
category: dense
tags: [already_holds]
scene: ../scenes/breakfast.yaml
instruction: put the banana near the bowl
expect:
  - all: [[near, banana, bowl]]
