id: pref2-night-03
category: put-away
scene: scenes/nightstand_now_1.yaml
memory: [scenes/nightstand_2026-12-16.yaml, scenes/nightstand_2026-12-20.yaml]
today: 2026-12-21
instruction: put my watch away
expect:
  - all:
      - ["on", watch, trinket_dish]
may_move: []
