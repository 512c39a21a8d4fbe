id: clutter-breakfast-taken
category: make_room
tags: [taken]
scene: ../scenes/breakfast.yaml
instruction: put the salt shaker on the saucer
may_move: [cup]
expect:
  - all: [["on", salt, saucer]]
