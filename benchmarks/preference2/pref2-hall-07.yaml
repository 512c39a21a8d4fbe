id: pref2-hall-07
category: like-named
scene: scenes/hallway_now_1.yaml
memory: [scenes/hallway_2026-12-14.yaml, scenes/hallway_guests.yaml, scenes/hallway_2026-12-20.yaml]
today: 2026-12-21
instruction: like yesterday please
expect:
  - all:
      - ["on", keys_1, key_bowl]
      - [in_front_of, wallet, key_bowl]
      - [left_of, sunglasses_case, lamp]
      - ["on", phone, charging_pad]
      - ["on", earbuds, valet_tray]
      - ["on", lip_balm, valet_tray]
may_move: []
why: "today is 2026-12-21, yesterday's memory is 2026-12-20"
tags: [yesterday]
