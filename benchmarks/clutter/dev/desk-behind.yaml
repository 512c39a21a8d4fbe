id: clutter-desk-behind
category: dense
scene: ../scenes/desk.yaml
instruction: put the stapler behind the coaster
expect:
  - all: [[behind, stapler, coaster]]
