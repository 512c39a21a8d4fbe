id: phys4-jeweller-04
scene: scenes/jeweller.yaml
instruction: put the loupe in the dish even if the ring has to come out
expect:
  - all: [['on', loupe, dish]]
may_move: [ring]
why: 'the dish''s floor is 80 mm across with the ring in the middle: the 40 mm loupe cannot sit beside it, so the ring has to come out'
category: make-room
tags: [container, make-room, goal-taken]
