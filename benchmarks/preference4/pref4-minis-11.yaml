id: pref4-minis-11
scene: scenes/minis_c1.yaml
memory:
  - scenes/minis_batch.yaml
  - scenes/minis_base.yaml
today: 2025-07-14
instruction: "put away the hobby knife"
expect:
  - all: [["on", hobby_knife, tool_tin]]
category: preference
tags: [put-away, single]
