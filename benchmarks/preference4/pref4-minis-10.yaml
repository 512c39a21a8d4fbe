# all paint pots, the new green one included (rack rule); brushes and knife stay out; mug stays.
id: pref4-minis-10
scene: scenes/minis_c1.yaml
memory:
  - scenes/minis_batch.yaml
  - scenes/minis_base.yaml
today: 2025-07-14
instruction: "ok so I knocked over half the paint pots reaching for my coffee, can you stand them back in the rack where they were and leave the mug alone"
expect:
  - all: [["on", paint, paint_rack]]
category: preference
tags: [put-away-category, rambling, unseen-same-label, no-rule-left]
