id: pref4-vanity-11
scene: scenes/vanity_c2.yaml
memory:
  - scenes/vanity_everyday.yaml
  - scenes/vanity_nightout.yaml
  - scenes/vanity_0409.yaml
today: 2025-04-10
instruction: "put the pink perfume back on its tray"
expect:
  - all: [["on", perfume_2, perfume_tray]]
category: preference
tags: [where-it-belongs, colour-reference, single]
