id: workbench-refuse-1
category: refusal
scene: scenes/workbench_messy_1.yaml
memory:
  - scenes/workbench_mem_1.yaml
  - scenes/workbench_mem_2.yaml
  - scenes/workbench_mem_3.yaml
  - scenes/workbench_mem_4.yaml
today: 2026-12-21
instruction: set it up like that one time
expect_refusal: true
expect: []
why: '"that one time" fits two named setups (woodworking, electronics) and two plain days: ambiguous'
tags: [workbench]
