id: pref2-hall-10
category: unseen
scene: scenes/hallway_now_2.yaml
memory: [scenes/hallway_2026-12-14.yaml, scenes/hallway_2026-12-20.yaml]
today: 2026-12-21
instruction: put the keys away
expect:
  - all:
      - ["on", keys_1, key_bowl]
      - ["on", keys_2, key_bowl]
may_move: []
why: "keys_2 (red fob) was never remembered, but keys go in the bowl; keys_1 is already there"
tags: [new-object]
