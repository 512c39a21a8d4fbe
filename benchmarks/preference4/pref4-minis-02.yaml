# the green paint pot is new: paints go in the rack (free sixth slot). The mug has no rule.
id: pref4-minis-02
scene: scenes/minis_c1.yaml
memory:
  - scenes/minis_batch.yaml
  - scenes/minis_base.yaml
today: 2025-07-14
instruction: "tidy up my painting desk"
expect:
  - all: [["on", paint, paint_rack], ["on", brush_1, brush_rest], ["on", brush_2, brush_rest], ["on", hobby_knife, tool_tin]]
category: preference
tags: [tidy, newest-memory, unseen-same-label, no-rule-left, on-top-of-other]
