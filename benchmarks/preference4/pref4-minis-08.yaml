id: pref4-minis-08
scene: scenes/minis_c1.yaml
memory:
  - scenes/minis_batch.yaml
  - scenes/minis_base.yaml
today: 2025-07-14
instruction: "put everything back where it goes, and put my mug in front of the water pot"
expect:
  - all: [["on", paint, paint_rack], ["on", brush_1, brush_rest], ["on", brush_2, brush_rest], ["on", hobby_knife, tool_tin], [in_front_of, mug, water_pot]]
category: preference
tags: [restore-all, mixed-explicit, no-rule-given-place, unseen-same-label]
