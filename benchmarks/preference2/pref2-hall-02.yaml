id: pref2-hall-02
category: restore
scene: scenes/hallway_now_1.yaml
memory: [scenes/hallway_2026-12-14.yaml, scenes/hallway_guests.yaml]
today: 2026-12-21
instruction: Make it look like it did before.
expect:
  - all:
      - ["on", keys_1, key_bowl]
      - ["on", wallet, valet_tray]
      - [in_front_of, sunglasses_case, lamp]
      - ["on", phone, charging_pad]
      - ["on", earbuds, valet_tray]
      - ["on", lip_balm, valet_tray]
may_move: []
why: "only two memories; the most recent one is the guests arrangement (wallet in the tray, case in front of the lamp)"
tags: [latest-wins]
