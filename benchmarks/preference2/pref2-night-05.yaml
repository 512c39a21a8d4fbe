id: pref2-night-05
category: put-away
scene: scenes/nightstand_now_1.yaml
memory: [scenes/nightstand_2026-12-16.yaml, scenes/nightstand_2026-12-20.yaml]
today: 2026-12-21
instruction: put my water glass back
expect:
  - all:
      - ["on", water_glass, coaster]
may_move: [tea_mug]
why: "the glass belongs on the coaster, where the tea mug now stands: the mug must be moved aside first"
tags: [make-room]
