id: pref2-night-09
category: no-rule
scene: scenes/nightstand_now_3.yaml
memory: [scenes/nightstand_2026-12-16.yaml, scenes/nightstand_2026-12-20.yaml]
today: 2026-12-21
instruction: put things back where they belong
expect:
  - all:
      - ["on", glasses_case, book]
      - ["on", watch, trinket_dish]
may_move: []
why: "the pill bottle in the dish and the remote in front of the lamp were never remembered: they must stay where they are"
tags: [extra-object]
