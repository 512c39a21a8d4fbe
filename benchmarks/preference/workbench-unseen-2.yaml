id: workbench-unseen-2
category: unseen
scene: scenes/workbench_messy_2.yaml
memory:
  - scenes/workbench_mem_1.yaml
  - scenes/workbench_mem_2.yaml
  - scenes/workbench_mem_3.yaml
  - scenes/workbench_mem_4.yaml
today: 2026-12-21
instruction: tidy up the bench
expect:
  - all:
      - ["on", screwdriver, tool_tray]
      - ["on", pliers, tool_tray]
      - [in_front_of, hammer, tool_tray]
      - [right_of, tape_measure, tool_tray]
      - [in_front_of, safety_glasses, hammer]
      - [in_front_of, jar, vise]
      - [right_of, drill, hammer]
why: 'two screwdrivers out, one of them new: both go in the tool tray; safety glasses back in front of the hammer'
tags: [workbench, new-object]
