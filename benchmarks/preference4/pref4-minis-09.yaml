# UNSURE: the ink bottle was never seen; expected to go with the paints (same kind of dropper bottle),
# into the free slot of the paint rack.
id: pref4-minis-09
scene: scenes/minis_c2.yaml
memory:
  - scenes/minis_batch.yaml
  - scenes/minis_base.yaml
today: 2025-07-14
instruction: "tidy pls"
expect:
  - all: [["on", brush, brush_rest], ["on", clippers, tool_tin], ["on", ink, paint_rack]]
category: preference
tags: [tidy, terse, unseen-category, unsure]
