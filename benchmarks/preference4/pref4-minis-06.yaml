id: pref4-minis-06
scene: scenes/minis_c2.yaml
memory:
  - scenes/minis_batch.yaml
  - scenes/minis_base.yaml
today: 2025-07-14
instruction: "just the brushes back on the rest"
expect:
  - all: [["on", brush, brush_rest]]
category: preference
tags: [partial, put-away-category, label-argument, on-top-of-other]
