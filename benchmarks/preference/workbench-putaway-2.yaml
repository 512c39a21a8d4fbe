id: workbench-putaway-2
category: put-away
scene: scenes/workbench_messy_1.yaml
memory:
  - scenes/workbench_mem_1.yaml
  - scenes/workbench_mem_2.yaml
  - scenes/workbench_mem_3.yaml
  - scenes/workbench_mem_4.yaml
today: 2026-12-21
instruction: put the hammer back
expect:
  - all:
      - [in_front_of, hammer, tool_tray]
why: the hammer lives in front of the tool tray (only the older electronics setup had it inside)
tags: [workbench, single-object]
