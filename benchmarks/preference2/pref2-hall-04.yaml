id: pref2-hall-04
category: put-away
scene: scenes/hallway_now_1.yaml
memory: [scenes/hallway_2026-12-14.yaml, scenes/hallway_guests.yaml, scenes/hallway_2026-12-20.yaml]
today: 2026-12-21
instruction: wallet back to its usual spot pls
expect:
  - all:
      - [in_front_of, wallet, key_bowl]
may_move: []
why: "the guests memory put the wallet in the tray, but the latest one (2026-12-20) has it in front of the bowl"
tags: [latest-wins]
