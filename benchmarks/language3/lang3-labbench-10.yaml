id: lang3-labbench-10
scene: scenes/lab_bench.yaml
instruction: put the small beaker in front of the tray, uh no, to the left of the notebook
expect:
- all: [[left_of, beaker_1, notebook]]
category: correction
tags: [correction]
