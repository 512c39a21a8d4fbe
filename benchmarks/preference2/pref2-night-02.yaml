id: pref2-night-02
category: restore
scene: scenes/nightstand_now_1.yaml
memory: [scenes/nightstand_2026-12-16.yaml]
today: 2026-12-21
instruction: put my bedside stuff back how it was
expect:
  - all:
      - ["on", water_glass, coaster]
      - [in_front_of, glasses_case, lamp]
      - ["on", watch, trinket_dish]
      - ["on", hair_clip_1, trinket_dish]
      - [in_front_of, phone, alarm_clock]
may_move: [tea_mug]
why: "only the 12-16 memory: glasses case in front of the lamp; mug may be moved off the coaster"
tags: [make-room]
