id: phys3-potting-4
scene: scenes/potting_bench.yaml
instruction: put the plant labels on the seed packet
expect:
- all:
  - ['on', plant_labels, seed_packet]
category: flat
tags: [onto-thin]
