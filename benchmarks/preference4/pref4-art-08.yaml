id: pref4-art-08
scene: scenes/art_c1.yaml
memory:
  - scenes/art_paintday.yaml
  - scenes/art_tidy.yaml
today: 2025-05-21
instruction: "put everything back, and the toy car goes with the playdough"
expect:
  - all: [["on", crayon_1, crayon_box], ["on", crayon_2, crayon_box], ["on", crayon_4, crayon_box], ["on", marker_2, marker_box], [together, playdough_1, playdough_2], [behind, playdough_2, marker_box], [right_of, scissors, paper], [in_front_of, scissors, glue_stick], [near, toy_car, playdough]]
category: preference
tags: [restore-all, mixed-explicit, no-rule-given-place, unseen-same-label]
