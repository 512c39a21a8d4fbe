id: pref2-craft-03
category: put-away
scene: scenes/craft_now_1.yaml
memory: [scenes/craft_2026-12-12.yaml, scenes/craft_2026-12-20.yaml]
today: 2026-12-21
instruction: scissors back please
expect:
  - all:
      - [in_front_of, scissors, pencil_tray]
may_move: []
why: "12-12 had them right of the tray, the latest (12-20) in front of it"
tags: [latest-wins]
