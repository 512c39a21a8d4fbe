id: lang3-labbench-01
scene: scenes/lab_bench.yaml
instruction: put the smallest beaker on the tray
expect:
- all: [['on', beaker_1, tray]]
category: comparative
tags: [superlative]
