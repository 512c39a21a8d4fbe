id: lang3-pharmacy-01
scene: scenes/pharmacy.yaml
instruction: put the white pill bottle on the scale, I need to weigh it
expect:
- all: [['on', bottle_2, scale]]
may_move: [bandages]
why: the bandage box covers the scale, it must come off first
category: make_room
tags: [goal_taken, color]
