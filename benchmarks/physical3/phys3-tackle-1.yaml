id: phys3-tackle-1
scene: scenes/tackle_table.yaml
instruction: put the bait box in the tackle box
expect:
- all:
  - ['on', bait_box, tackle_box]
may_move: [sinker_box, lure_box]
why: 12 cm long boxes can only be gripped across 5 cm; bait box is pinned by the cooler and the sinker box, which is pinned by the lure box
category: chain
tags: [boxed-in]
