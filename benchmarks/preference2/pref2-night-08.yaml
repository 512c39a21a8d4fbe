id: pref2-night-08
category: partial
scene: scenes/nightstand_now_2.yaml
memory: [scenes/nightstand_2026-12-16.yaml, scenes/nightstand_2026-12-20.yaml]
today: 2026-12-21
instruction: tidy up
expect:
  - all:
      - ["on", glasses_case, book]
      - ["on", hair_clip_1, trinket_dish]
      - ["on", hair_clip_2, trinket_dish]
      - [in_front_of, phone, alarm_clock]
      - ["on", water_glass, coaster]
may_move: []
why: "watch is not here today; new clip goes with the clips; remote and pill bottle have no rule and stay"
tags: [missing-objects, new-object, extra-object]
