id: pref2-hall-06
category: like-named
scene: scenes/hallway_now_1.yaml
memory: [scenes/hallway_2026-12-14.yaml, scenes/hallway_guests.yaml, scenes/hallway_2026-12-20.yaml]
today: 2026-12-21
instruction: can you set it up like when we had guests
expect:
  - all:
      - ["on", keys_1, key_bowl]
      - ["on", wallet, valet_tray]
      - [in_front_of, sunglasses_case, lamp]
      - ["on", phone, charging_pad]
      - ["on", earbuds, valet_tray]
      - ["on", lip_balm, valet_tray]
may_move: []
why: "named memory 'guests' (2026-12-19), not the latest one"
tags: [named]
