id: lang3-labbench-12
scene: scenes/lab_bench.yaml
instruction: 'tidy up a bit: the scalpel and the pipette go on the tray'
expect:
- all: [['on', scalpel, tray], ['on', pipette, tray]]
category: tidy
tags: [tidy]
