id: p2-cafe-coaster-already
scene: scenes/cafe_counter.yaml
category: needless
instruction: "put the coaster on the tray"
expect:
  - all: [["on", coaster, tray]]
may_move: []
why: "the coaster already lies on the tray"
tags: ["already-true"]
