id: workbench-named-1
category: like-named
scene: scenes/workbench_messy_1.yaml
memory:
  - scenes/workbench_mem_1.yaml
  - scenes/workbench_mem_2.yaml
  - scenes/workbench_mem_3.yaml
  - scenes/workbench_mem_4.yaml
today: 2026-12-21
instruction: set it up for woodworking
expect:
  - all:
      - ["on", screwdriver, tool_tray]
      - ["on", pliers, tool_tray]
      - [in_front_of, hammer, tool_tray]
      - ["on", tape_measure, tool_tray]
      - [right_of, safety_glasses, drill]
      - [in_front_of, jar, vise]
      - [right_of, drill, hammer]
why: 'woodworking: the tape measure in the tool tray, safety glasses right of the drill'
tags: [workbench, name]
