id: pref2-hall-12
category: partial
scene: scenes/hallway_now_2.yaml
memory: [scenes/hallway_2026-12-14.yaml, scenes/hallway_2026-12-20.yaml]
today: 2026-12-21
instruction: put everything back the way it was
expect:
  - all:
      - ["on", keys_1, key_bowl]
      - ["on", keys_2, key_bowl]
      - [in_front_of, wallet, key_bowl]
      - [left_of, sunglasses_case, lamp]
      - ["on", lip_balm, valet_tray]
      - ["on", lip_balm_2, valet_tray]
may_move: []
why: "phone and earbuds case are gone today; the new keys and lip balm follow their kind; gloves and usb stick have no rule and stay"
tags: [missing-objects, new-object, extra-object]
