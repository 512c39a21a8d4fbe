id: lang4-workbench-10
scene: scenes/garage_workbench.yaml
instruction: "lay the wrench on top of the hammer"
expect:
  - all: [["on", "wrench", "hammer"]]
category: stacking
tags: [stacking]
