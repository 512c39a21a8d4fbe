id: pref2-craft-08
category: unseen
scene: scenes/craft_now_2.yaml
memory: [scenes/craft_2026-12-12.yaml, scenes/craft_2026-12-20.yaml]
today: 2026-12-21
instruction: put the pens away
expect:
  - all:
      - ["on", pen_1, pencil_tray]
      - ["on", pen_3, pencil_tray]
may_move: []
why: "the red pen is new; pens go in the pencil tray"
tags: [new-object]
