id: pref2-hall-05
category: put-away
scene: scenes/hallway_now_1.yaml
memory: [scenes/hallway_2026-12-14.yaml, scenes/hallway_guests.yaml]
today: 2026-12-21
instruction: "Where does my wallet live? Put it there."
expect:
  - all:
      - ["on", wallet, valet_tray]
may_move: []
why: "with only 12-14 and 12-19 remembered, the latest (12-19, guests) has the wallet in the tray"
tags: [latest-wins]
