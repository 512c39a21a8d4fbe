id: pref2-hall-13
category: no-rule
scene: scenes/hallway_now_1.yaml
memory: [scenes/hallway_2026-12-20.yaml]
today: 2026-12-21
instruction: clean up this mess, everything back in its place
expect:
  - all:
      - ["on", keys_1, key_bowl]
      - [in_front_of, wallet, key_bowl]
      - [left_of, sunglasses_case, lamp]
      - ["on", phone, charging_pad]
      - ["on", earbuds, valet_tray]
      - ["on", lip_balm, valet_tray]
may_move: []
why: "the dog leash was never part of a remembered arrangement: it has no place and must stay where it is"
tags: [extra-object]
