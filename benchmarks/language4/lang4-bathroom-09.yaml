id: lang4-bathroom-09
scene: scenes/bathroom_counter.yaml
instruction: "put the front toothbrush next to the cup"
expect:
  - all: [["beside", "toothbrush_2", "cup"]]
category: reference
tags: [position-reference]
