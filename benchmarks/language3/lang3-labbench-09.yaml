id: lang3-labbench-09
scene: scenes/lab_bench.yaml
instruction: put the wash bottle between the middle beaker and the test tube rack
expect:
- all: [[between, wash_bottle, beaker_2, rack]]
category: between
tags: [between, middle]
