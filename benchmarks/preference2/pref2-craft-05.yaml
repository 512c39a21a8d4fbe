id: pref2-craft-05
category: like-named
scene: scenes/craft_now_1.yaml
memory: [scenes/craft_2026-12-12.yaml, scenes/craft_card_making.yaml, scenes/craft_2026-12-20.yaml]
today: 2026-12-21
instruction: set me up like for card making
expect:
  - all:
      - ["on", pen_1, pencil_tray]
      - ["on", pen_2, pencil_tray]
      - ["on", pencil, pencil_tray]
      - ["on", craft_knife, cutting_mat]
      - ["on", scissors, cutting_mat]
      - ["on", tape_1, cutting_mat]
      - ["on", tape_2, cutting_mat]
      - ["on", glue_stick, cutting_mat]
      - [right_of, bead_box, tape_tin]
may_move: []
why: "named memory 'card making': tapes, scissors, glue stick and knife out on the cutting mat"
tags: [named]
