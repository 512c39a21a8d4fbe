id: bathroom-restore-2
category: restore
scene: scenes/bathroom_messy_5.yaml
memory:
  - scenes/bathroom_mem_1.yaml
  - scenes/bathroom_mem_2.yaml
  - scenes/bathroom_mem_3.yaml
today: 2026-12-21
instruction: put everything back where it belongs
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
why: 'bottles in the basket, razor and cup in the tray: everything must swap back; the soap dish was pushed and stays where it is'
tags: [bathroom, wrong-container]
