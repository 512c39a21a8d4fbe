# "brushes" = the two paintbrushes.
id: pref4-art-09
scene: scenes/art_c2.yaml
memory:
  - scenes/art_paintday.yaml
  - scenes/art_tidy.yaml
today: 2025-05-21
instruction: "put teh brushes bak on the tray"
expect:
  - all: [["on", paintbrush, art_tray]]
category: preference
tags: [put-away-category, typo, label-argument, synonym]
