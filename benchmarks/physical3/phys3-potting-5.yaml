id: phys3-potting-5
scene: scenes/potting_bench.yaml
instruction: put the gloves in the seed tray
expect:
- all:
  - ['on', gloves, seed_tray]
category: flat
tags: [2cm-thick]
