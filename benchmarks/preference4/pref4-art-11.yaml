# monday = 19 May. "paint things" = paint box, water cup and the two paintbrushes; the glue stick,
# the new yellow marker and the sponge stay where they are.
id: pref4-art-11
scene: scenes/art_c2.yaml
memory:
  - scenes/art_paintday.yaml
  - scenes/art_tidy.yaml
today: 2025-05-21
instruction: "my kid made a mess with the paints again... could you put the paint things back how they were on monday?"
expect:
  - all: [["on", paint_set, art_tray], ["on", water_cup, art_tray], ["on", paintbrush, art_tray]]
category: preference
tags: [partial, dated-memory, weekday, rambling, group-by-purpose, judgment-call]
