id: pref2-hall-08
category: like-named
scene: scenes/hallway_now_1.yaml
memory: [scenes/hallway_2026-12-14.yaml, scenes/hallway_guests.yaml, scenes/hallway_2026-12-20.yaml]
today: 2026-12-21
instruction: arrange the console like it was on 2026-12-19
expect:
  - all:
      - ["on", keys_1, key_bowl]
      - ["on", wallet, valet_tray]
      - [in_front_of, sunglasses_case, lamp]
      - ["on", phone, charging_pad]
      - ["on", earbuds, valet_tray]
      - ["on", lip_balm, valet_tray]
may_move: []
why: "the memory recorded 2026-12-19 is the guests arrangement"
tags: [date]
