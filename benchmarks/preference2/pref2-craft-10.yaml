id: pref2-craft-10
category: partial
scene: scenes/craft_now_2.yaml
memory: [scenes/craft_2026-12-12.yaml, scenes/craft_2026-12-20.yaml]
today: 2026-12-21
instruction: Tidy up the desk.
expect:
  - all:
      - ["on", pen_1, pencil_tray]
      - ["on", pen_3, pencil_tray]
      - ["on", pencil, pencil_tray]
      - ["on", craft_knife, pencil_tray]
      - [in_front_of, scissors, pencil_tray]
      - ["on", tape_1, tape_tin]
      - ["on", tape_3, tape_tin]
      - [right_of, glue_stick, tape_tin]
      - [right_of, bead_box, tape_tin]
may_move: []
why: "blue pen and mint tape are gone; new red pen and gold tape follow their kind; the paintbrush has no rule and stays"
tags: [missing-objects, new-object, extra-object]
