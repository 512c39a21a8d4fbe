id: workbench-putaway-1
category: put-away
scene: scenes/workbench_messy_1.yaml
memory:
  - scenes/workbench_mem_1.yaml
  - scenes/workbench_mem_2.yaml
  - scenes/workbench_mem_3.yaml
  - scenes/workbench_mem_4.yaml
today: 2026-12-21
instruction: put the screwdrivers away
expect:
  - all:
      - ["on", screwdriver, tool_tray]
tags: [workbench, label-plural]
