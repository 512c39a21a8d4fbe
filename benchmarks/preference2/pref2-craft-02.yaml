id: pref2-craft-02
category: restore
scene: scenes/craft_now_1.yaml
memory: [scenes/craft_2026-12-12.yaml]
today: 2026-12-21
instruction: put all my stuff back where it goes
expect:
  - all:
      - ["on", pen_1, pencil_tray]
      - ["on", pen_2, pencil_tray]
      - ["on", pencil, pencil_tray]
      - ["on", craft_knife, pencil_tray]
      - [right_of, scissors, pencil_tray]
      - ["on", tape_1, tape_tin]
      - ["on", tape_2, tape_tin]
      - [right_of, glue_stick, tape_tin]
      - [right_of, bead_box, tape_tin]
may_move: []
