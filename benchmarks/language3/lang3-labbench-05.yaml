id: lang3-labbench-05
scene: scenes/lab_bench.yaml
instruction: line the beakers up from biggest to smallest, left to right
expect:
- all: [[left_of, beaker_3, beaker_2], [left_of, beaker_2, beaker_1]]
category: line_up
tags: [line_up, comparative]
