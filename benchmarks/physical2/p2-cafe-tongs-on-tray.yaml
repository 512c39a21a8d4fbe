id: p2-cafe-tongs-on-tray
scene: scenes/cafe_counter.yaml
category: tight
instruction: "put the tongs on the tray"
expect:
  - all: [["on", tongs, tray]]
why: "the tongs lie 2 cm from the spoon and the white mug; the tray already carries the coaster, two croissants and the bill, leaving a strip about 7 cm wide"
tags: ["close-neighbours", "crowded-support"]
