id: lang4-bathroom-05
scene: scenes/bathroom_counter.yaml
instruction: "keep the razor away from the toothbrushes"
expect:
  - all: [["far_from", "razor", "toothbrush"]]
category: keep-away
tags: [keep-away, plural-reference, sharp]
