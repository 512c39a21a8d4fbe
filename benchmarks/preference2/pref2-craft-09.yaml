id: pref2-craft-09
category: unseen
scene: scenes/craft_now_2.yaml
memory: [scenes/craft_2026-12-12.yaml, scenes/craft_2026-12-20.yaml]
today: 2026-12-21
instruction: the gold washi tape is new, put it where the tapes go
expect:
  - all:
      - ["on", tape_3, tape_tin]
may_move: []
tags: [new-object]
