id: lang4-workbench-01
scene: scenes/garage_workbench.yaml
instruction: "put the screwdrivers and the wrench in the toolbox"
expect:
  - all: [["on", "screwdriver", "toolbox"], ["on", "wrench", "toolbox"]]
category: placement
tags: [plural, container, conjunction]
