id: pref4-art-06
scene: scenes/art_c1.yaml
memory:
  - scenes/art_paintday.yaml
  - scenes/art_tidy.yaml
today: 2025-05-21
instruction: "just the markers back in their box"
expect:
  - all: [["on", marker, marker_box]]
category: preference
tags: [partial, put-away-category, label-argument]
