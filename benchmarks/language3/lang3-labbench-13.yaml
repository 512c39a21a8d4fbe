id: lang3-labbench-13
scene: scenes/lab_bench.yaml
instruction: move the goggles so they're in front of the test tube rack
expect:
- all: [[in_front_of, goggles, rack]]
category: position
tags: [chatty]
