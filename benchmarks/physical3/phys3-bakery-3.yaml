id: phys3-bakery-3
scene: scenes/bakery_counter.yaml
instruction: move both croissants from the tray into the bread basket
expect:
- all:
  - ['on', croissant_1, bread_basket]
  - ['on', croissant_2, bread_basket]
category: pack
tags: [several]
