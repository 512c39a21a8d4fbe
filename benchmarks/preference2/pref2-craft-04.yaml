id: pref2-craft-04
category: put-away
scene: scenes/craft_now_1.yaml
memory: [scenes/craft_2026-12-12.yaml, scenes/craft_card_making.yaml, scenes/craft_2026-12-20.yaml]
today: 2026-12-21
instruction: pens away
expect:
  - all:
      - ["on", pen, pencil_tray]
may_move: []
why: "both pens (label pen) go in the pencil tray; the pencil is not asked for"
