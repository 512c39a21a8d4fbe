id: pref2-dine-03
category: put-away
scene: scenes/dining_now_1.yaml
memory: [scenes/dining_2026-12-13.yaml, scenes/dining_date_night.yaml, scenes/dining_2026-12-20.yaml]
today: 2026-12-21
instruction: fork back please
expect:
  - all:
      - ["on", fork, napkin]
may_move: []
why: "latest memory puts the fork on the napkin (which is already in its place)"
tags: [latest-wins]
