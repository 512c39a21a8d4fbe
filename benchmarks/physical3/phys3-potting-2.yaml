id: phys3-potting-2
scene: scenes/potting_bench.yaml
instruction: put the seedling pots in the seed tray
expect:
- all:
  - ['on', seedling_pot_1, seed_tray]
  - ['on', seedling_pot_2, seed_tray]
  - ['on', seedling_pot_3, seed_tray]
category: pack
tags: [several, square-in-square]
