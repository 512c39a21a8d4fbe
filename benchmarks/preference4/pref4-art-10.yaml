# only the yellow tub is out of place; the red one is already home.
id: pref4-art-10
scene: scenes/art_c1.yaml
memory:
  - scenes/art_paintday.yaml
  - scenes/art_tidy.yaml
today: 2025-05-21
instruction: "playdough back where it goes"
expect:
  - all: [[together, playdough_1, playdough_2], [behind, playdough_2, marker_box]]
category: preference
tags: [where-it-belongs, terse, label-argument]
