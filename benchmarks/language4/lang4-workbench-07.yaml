id: lang4-workbench-07
scene: scenes/garage_workbench.yaml
instruction: "pls put hammer n pliers in da toolbox thx"
expect:
  - all: [["on", "hammer", "toolbox"], ["on", "pliers", "toolbox"]]
category: placement
tags: [text-speak, plural, container]
