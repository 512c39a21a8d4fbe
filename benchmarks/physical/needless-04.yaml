id: phys-needless-04
category: needless
tags: [already-holds]
scene: scenes/pantry_counter.yaml
instruction: put the red mug next to the green mug
why: the two mugs already stand 1.5 cm apart
may_move: []
expect:
  - all: [[beside, mug_red, mug_green]]
