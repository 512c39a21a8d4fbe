# wednesday = 9 July ("batch painting"): red, blue, yellow in a row at the front, the rest as usual.
id: pref4-minis-05
scene: scenes/minis_c1.yaml
memory:
  - scenes/minis_batch.yaml
  - scenes/minis_base.yaml
today: 2025-07-14
instruction: "like on wednesday"
expect:
  - all: [[together, paint_1, paint_2, paint_3], [in_front_of, paint_1, palette], [in_front_of, paint_2, water_pot], ["on", paint_5, paint_rack], ["on", paint_6, paint_rack], ["on", brush_1, brush_rest], ["on", brush_2, brush_rest], ["on", hobby_knife, tool_tin]]
category: preference
tags: [dated-memory, weekday, older-memory, unseen-same-label, no-rule-left, terse]
