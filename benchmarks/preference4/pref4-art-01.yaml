# the purple crayon is new: crayons go in the crayon box. The toy car has no rule: it stays.
id: pref4-art-01
scene: scenes/art_c1.yaml
memory:
  - scenes/art_paintday.yaml
  - scenes/art_tidy.yaml
today: 2025-05-21
instruction: "tidy the art table"
expect:
  - all: [["on", crayon_1, crayon_box], ["on", crayon_2, crayon_box], ["on", crayon_4, crayon_box], ["on", marker_2, marker_box], [together, playdough_1, playdough_2], [behind, playdough_2, marker_box], [right_of, scissors, paper], [in_front_of, scissors, glue_stick]]
category: preference
tags: [tidy, newest-memory, unseen-same-label, no-rule-left, terse]
