# "clear" = put everything away as in the newest (tidy) arrangement; the sponge has no rule and stays.
id: pref4-art-05
scene: scenes/art_c2.yaml
memory:
  - scenes/art_paintday.yaml
  - scenes/art_tidy.yaml
today: 2025-05-21
instruction: "clear the table, everything back where it lives"
expect:
  - all: [["on", paint_set, art_tray], ["on", water_cup, art_tray], ["on", paintbrush, art_tray], [right_of, glue_stick, paper], ["on", marker_4, marker_box]]
category: preference
tags: [clear-table, newest-memory, unseen-same-label, no-rule-left]
