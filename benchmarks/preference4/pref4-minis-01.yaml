id: pref4-minis-01
scene: scenes/minis_c1.yaml
memory:
  - scenes/minis_batch.yaml
  - scenes/minis_base.yaml
today: 2025-07-14
instruction: "put the red and the blue paint back"
expect:
  - all: [["on", paint_1, paint_rack], ["on", paint_2, paint_rack]]
category: preference
tags: [partial, colour-reference, where-it-belongs]
