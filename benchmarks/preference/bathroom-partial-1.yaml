id: bathroom-partial-1
category: partial
scene: scenes/bathroom_messy_4.yaml
memory:
  - scenes/bathroom_mem_1.yaml
  - scenes/bathroom_mem_2.yaml
  - scenes/bathroom_mem_3.yaml
today: 2026-12-21
instruction: tidy up the counter
expect:
  - all:
      - ["on", perfume, tray]
      - ["on", lotion, tray]
      - [right_of, cup, tray]
      - [left_of, cup, tissue_box]
      - ["on", soap, soap_dish]
      - ["on", hairbrush, basket]
      - [behind, jar, soap_dish]
      - [right_of, razor, soap_dish]
may_move: []
why: comb and deodorant are gone; the toothpaste was never seen (no toothbrush things remembered) and stays
tags: [bathroom, missing-object, unknown-object]
