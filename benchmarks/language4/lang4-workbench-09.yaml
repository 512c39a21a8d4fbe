id: lang4-workbench-09
scene: scenes/garage_workbench.yaml
instruction: "clear the tray"
expect:
  - all: [["off", "wrench", "tray"], ["off", "screwdriver_2", "tray"]]
category: clear
tags: [clear, terse]
