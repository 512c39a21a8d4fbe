id: phys3-potting-1
scene: scenes/potting_bench.yaml
instruction: put the small pot in the big pot
expect:
- all:
  - ['on', small_pot, big_pot]
category: container
tags: [round-in-round, rim]
