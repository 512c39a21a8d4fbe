id: workbench-unseen-1
category: unseen
scene: scenes/workbench_messy_2.yaml
memory:
  - scenes/workbench_mem_1.yaml
  - scenes/workbench_mem_2.yaml
  - scenes/workbench_mem_3.yaml
  - scenes/workbench_mem_4.yaml
today: 2026-12-21
instruction: put the green screwdriver away
expect:
  - all:
      - ["on", screwdriver_3, tool_tray]
why: the green screwdriver was never seen; screwdrivers go in the tool tray
tags: [workbench, new-object]
