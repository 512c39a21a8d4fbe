id: lang4-bathroom-11
scene: scenes/bathroom_counter.yaml
instruction: "put the toothpaste between the two toothbrushes"
expect:
  - all: [["between", "toothpaste", "toothbrush_1", "toothbrush_2"]]
category: placement
tags: [between, count]
