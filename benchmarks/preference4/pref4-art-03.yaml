# friday = 16 May ("painting day"): paint box and brushes onto the paper, water cup and glue stick to the
# right; the drawing mess is put back as it was that day too. Toy car stays.
id: pref4-art-03
scene: scenes/art_c1.yaml
memory:
  - scenes/art_paintday.yaml
  - scenes/art_tidy.yaml
today: 2025-05-21
instruction: "set the table up like it was on friday"
expect:
  - all: [["on", paint_set, paper], ["on", paintbrush_1, paper], ["on", paintbrush_2, paper], [right_of, water_cup, paper], [right_of, glue_stick, water_cup], ["on", crayon_1, crayon_box], ["on", crayon_2, crayon_box], ["on", crayon_4, crayon_box], ["on", marker_2, marker_box], [together, playdough_1, playdough_2], [behind, playdough_2, marker_box], [right_of, scissors, paper]]
category: preference
tags: [dated-memory, weekday, older-memory, unseen-same-label, no-rule-left]
