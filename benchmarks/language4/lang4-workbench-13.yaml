id: lang4-workbench-13
scene: scenes/garage_workbench.yaml
instruction: "keep the box cutter well away from the pliers"
expect:
  - all: [["far_from", "utility_knife", "pliers"]]
category: keep-away
tags: [keep-away, synonym, sharp]
