id: lang3-labbench-06
scene: scenes/lab_bench.yaml
instruction: put the beaker on the notebook
expect: []
expect_refusal: true
why: three beakers and nothing says which
category: refusal
tags: [ambiguous]
