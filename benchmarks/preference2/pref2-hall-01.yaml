id: pref2-hall-01
category: restore
scene: scenes/hallway_now_1.yaml
memory: [scenes/hallway_2026-12-14.yaml, scenes/hallway_guests.yaml, scenes/hallway_2026-12-20.yaml]
today: 2026-12-21
instruction: tidy up the hallway table please
expect:
  - all:
      - ["on", keys_1, key_bowl]
      - [in_front_of, wallet, key_bowl]
      - [left_of, sunglasses_case, lamp]
      - ["on", phone, charging_pad]
      - ["on", earbuds, valet_tray]
      - ["on", lip_balm, valet_tray]
may_move: []
why: "latest memory (2026-12-20) rules: wallet in front of the bowl, case left of the lamp; the dog leash has no remembered place and stays"
tags: [latest-wins, extra-object]
