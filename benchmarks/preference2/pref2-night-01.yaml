id: pref2-night-01
category: restore
scene: scenes/nightstand_now_1.yaml
memory: [scenes/nightstand_2026-12-16.yaml, scenes/nightstand_2026-12-20.yaml]
today: 2026-12-21
instruction: tidy the nightstand
expect:
  - all:
      - ["on", water_glass, coaster]
      - ["on", glasses_case, book]
      - ["on", watch, trinket_dish]
      - ["on", hair_clip_1, trinket_dish]
      - [in_front_of, phone, alarm_clock]
may_move: [tea_mug]
why: "latest (12-20) has the glasses case on the book; the tea mug sits on the glass's coaster and may only be moved aside"
tags: [latest-wins, make-room]
