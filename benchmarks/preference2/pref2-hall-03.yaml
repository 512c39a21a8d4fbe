id: pref2-hall-03
category: put-away
scene: scenes/hallway_now_1.yaml
memory: [scenes/hallway_2026-12-14.yaml, scenes/hallway_guests.yaml, scenes/hallway_2026-12-20.yaml]
today: 2026-12-21
instruction: put the keys where they go
expect:
  - all:
      - ["on", keys_1, key_bowl]
may_move: []
