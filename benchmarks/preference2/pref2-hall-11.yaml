id: pref2-hall-11
category: unseen
scene: scenes/hallway_now_2.yaml
memory: [scenes/hallway_2026-12-14.yaml, scenes/hallway_2026-12-20.yaml]
today: 2026-12-21
instruction: stick the lip balms back where they belong
expect:
  - all:
      - ["on", lip_balm, valet_tray]
      - ["on", lip_balm_2, valet_tray]
may_move: []
why: "the green lip balm is new; lip balm lives in the tray (the usb stick already in the tray stays)"
tags: [new-object]
