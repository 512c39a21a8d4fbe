id: phys3-potting-6
scene: scenes/potting_bench.yaml
instruction: put the seed box in the seed tray
expect:
- all:
  - ['on', seed_box, seed_tray]
may_move: [square_planter]
why: the 15 cm seed box can only be gripped front-to-back and the planter stands 3 mm behind it
category: make-room
tags: [boxed-in]
