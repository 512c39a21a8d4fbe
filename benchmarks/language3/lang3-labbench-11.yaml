id: lang3-labbench-11
scene: scenes/lab_bench.yaml
instruction: put the thermometer in the test tube rack
expect: []
expect_refusal: true
why: there is no thermometer on the bench
category: refusal
tags: [unknown_object]
