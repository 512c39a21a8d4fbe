id: pref3-bar-10
scene: scenes/bar_now_3.yaml
instruction: jigger back like martini night
memory: [scenes/bar_mem_martini.yaml, scenes/bar_mem_party.yaml]
today: 2026-12-21
expect:
- all:
  - [right_of, jigger, shaker]
may_move: [sunglasses]
why: sunglasses lie on the jigger spot right of the shaker
category: like_name
tags: [spot_taken]
