id: workbench-restore-1
category: restore
scene: scenes/workbench_messy_1.yaml
memory:
  - scenes/workbench_mem_1.yaml
  - scenes/workbench_mem_2.yaml
  - scenes/workbench_mem_3.yaml
  - scenes/workbench_mem_4.yaml
today: 2026-12-21
instruction: tidy up the workbench
expect:
  - all:
      - ["on", screwdriver, tool_tray]
      - ["on", pliers, tool_tray]
      - [in_front_of, hammer, tool_tray]
      - [right_of, tape_measure, tool_tray]
      - [in_front_of, safety_glasses, hammer]
      - [in_front_of, jar, vise]
      - [right_of, drill, hammer]
tags: [workbench, most-recent]
