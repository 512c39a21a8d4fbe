id: phys3-potting-3
scene: scenes/potting_bench.yaml
instruction: put the small pot into the square planter
expect:
- all:
  - ['on', small_pot, square_planter]
category: container
tags: [round-in-square, rim]
