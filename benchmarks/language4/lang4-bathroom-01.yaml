id: lang4-bathroom-01
scene: scenes/bathroom_counter.yaml
instruction: "put the toothbrushes in the basket"
expect:
  - all: [["on", "toothbrush", "basket"]]
category: placement
tags: [plural, container]
