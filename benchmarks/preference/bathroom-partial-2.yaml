id: bathroom-partial-2
category: partial
scene: scenes/bathroom_messy_6.yaml
memory:
  - scenes/bathroom_mem_1.yaml
  - scenes/bathroom_mem_2.yaml
  - scenes/bathroom_mem_3.yaml
today: 2026-12-21
instruction: clean up the counter
expect:
  - all:
      - ["on", perfume, tray]
      - ["on", lotion, tray]
      - [right_of, cup, tray]
      - [left_of, cup, tissue_box]
      - ["on", soap, soap_dish]
      - ["on", hairbrush, basket]
      - ["on", comb, basket]
      - ["on", deodorant, tray]
may_move: []
why: 'razor and jar are gone; the cotton buds box is new with no remembered place: it stays'
tags: [bathroom, missing-object, unknown-object]
