id: pref2-night-04
category: put-away
scene: scenes/nightstand_now_1.yaml
memory: [scenes/nightstand_2026-12-16.yaml, scenes/nightstand_2026-12-20.yaml]
today: 2026-12-21
instruction: glasses case back where it goes
expect:
  - all:
      - ["on", glasses_case, book]
may_move: []
why: "12-16 had it in front of the lamp, the latest (12-20) on the book"
tags: [latest-wins]
