id: pref4-minis-07
scene: scenes/minis_c2.yaml
memory:
  - scenes/minis_batch.yaml
  - scenes/minis_base.yaml
today: 2025-07-14
instruction: "put the clippers away"
expect:
  - all: [["on", clippers, tool_tin]]
category: preference
tags: [put-away, single]
