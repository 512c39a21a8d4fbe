id: phys3-bakery-5
scene: scenes/bakery_counter.yaml
instruction: lay the tongs on the display tray
expect:
- all:
  - ['on', tongs, display_tray]
why: 20 cm tongs fit on the tray beside the croissants if laid lengthwise along y
category: flat
tags: [tight-place]
