id: workbench-named-2
category: like-named
scene: scenes/workbench_messy_1.yaml
memory:
  - scenes/workbench_mem_1.yaml
  - scenes/workbench_mem_2.yaml
  - scenes/workbench_mem_3.yaml
  - scenes/workbench_mem_4.yaml
today: 2026-12-21
instruction: set it up like on 2026-12-16
expect:
  - all:
      - ["on", hammer, tool_tray]
      - [together, screwdriver_1, screwdriver_2, pliers]
      - [in_front_of, screwdriver, tool_tray]
      - [right_of, tape_measure, tool_tray]
      - [in_front_of, safety_glasses, screwdriver_2]
      - [in_front_of, jar, vise]
      - [in_front_of, drill, jar]
why: '12-16 is the electronics setup: hammer in the tray, screwdrivers and pliers lined up in front of it'
tags: [workbench, date]
