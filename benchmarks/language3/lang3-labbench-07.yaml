id: lang3-labbench-07
scene: scenes/lab_bench.yaml
instruction: can you put my goggles on the notebook
expect:
- all: [['on', goggles, notebook]]
category: 'on'
tags: [polite]
