id: workbench-partial-1
category: partial
scene: scenes/workbench_messy_4.yaml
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
      - [in_front_of, hammer, tool_tray]
      - [in_front_of, safety_glasses, hammer]
      - [in_front_of, jar, vise]
      - [right_of, drill, hammer]
may_move: []
why: pliers and tape measure are missing; the glue bottle was never seen and stays
tags: [workbench, missing-object, unknown-object]
