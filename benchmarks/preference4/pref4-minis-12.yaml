# "clear" = everything put away as in the newest arrangement; the mug (no rule) stays where it is.
id: pref4-minis-12
scene: scenes/minis_c1.yaml
memory:
  - scenes/minis_batch.yaml
  - scenes/minis_base.yaml
today: 2025-07-14
instruction: "Clear the desk please, everything back in its rack, rest or tin."
expect:
  - all: [["on", paint, paint_rack], ["on", brush_1, brush_rest], ["on", brush_2, brush_rest], ["on", hobby_knife, tool_tin]]
category: preference
tags: [clear-table, newest-memory, unseen-same-label, no-rule-left, polite]
