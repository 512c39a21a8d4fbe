id: lang4-workbench-08
scene: scenes/garage_workbench.yaml
instruction: "move the wrench and the small screwdriver off the tray onto the rag"
expect:
  - all: [["on", "wrench", "rag"], ["on", "screwdriver_2", "rag"]]
category: placement
tags: [comparison, plural, thin-support]
