id: phys4-post-09
scene: scenes/post.yaml
instruction: move the tape dispenser to the left of the pen cup
expect:
  - all: [[left_of, tape_dispenser, pen_cup]]
why: '0.7 kg weighted dispenser, gripped across its 60 mm width'
category: move
tags: [heavy, move, rubbery]
