id: p2-cafe-mug-on-coaster
scene: scenes/cafe_counter.yaml
category: flat
instruction: "put the white mug on the coaster"
expect:
  - all: [["on", mug_white, coaster]]
why: "the coaster itself lies on the tray, so the mug ends at tray + coaster height"
tags: ["flat-on-flat", "chain"]
