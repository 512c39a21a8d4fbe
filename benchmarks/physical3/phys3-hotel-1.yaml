id: phys3-hotel-1
scene: scenes/hotel_desk.yaml
instruction: put the mug on the left coaster
expect:
- all:
  - ['on', mug, coaster_1]
may_move: [glass]
why: the left coaster holds the glass; the 8.5 cm mug and the glass cannot share a 10 cm coaster
category: make-room
tags: [goal-taken]
