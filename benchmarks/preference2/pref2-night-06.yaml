id: pref2-night-06
category: like-named
scene: scenes/nightstand_now_1.yaml
memory: [scenes/nightstand_2026-12-16.yaml, scenes/nightstand_2026-12-20.yaml]
today: 2026-12-21
instruction: make it the way it was on the 16th
expect:
  - all:
      - ["on", water_glass, coaster]
      - [in_front_of, glasses_case, lamp]
      - ["on", watch, trinket_dish]
      - ["on", hair_clip_1, trinket_dish]
      - [in_front_of, phone, alarm_clock]
may_move: [tea_mug]
why: "the 16th (this month, today 2026-12-21) is the older memory: glasses case in front of the lamp"
tags: [date, make-room]
