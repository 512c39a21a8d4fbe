id: pref2-night-07
category: unseen
scene: scenes/nightstand_now_2.yaml
memory: [scenes/nightstand_2026-12-16.yaml, scenes/nightstand_2026-12-20.yaml]
today: 2026-12-21
instruction: put the hair clips away
expect:
  - all:
      - ["on", hair_clip_1, trinket_dish]
      - ["on", hair_clip_2, trinket_dish]
may_move: []
why: "the pink clip is new; hair clips go in the dish"
tags: [new-object]
