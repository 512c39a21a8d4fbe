id: bathroom-norule-1
category: no-rule
scene: scenes/bathroom_messy_3.yaml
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
      - ["on", comb, basket]
      - [behind, jar, soap_dish]
      - ["on", deodorant, tray]
      - [right_of, razor, soap_dish]
may_move: []
why: 'the hair dryer is in no memory and has no rule: it stays where it is'
tags: [bathroom, unknown-object]
