id: bathroom-named-2
category: like-named
scene: scenes/bathroom_messy_5.yaml
memory:
  - scenes/bathroom_mem_1.yaml
  - scenes/bathroom_mem_2.yaml
  - scenes/bathroom_mem_3.yaml
today: 2026-12-21
instruction: make it like on 2026-12-12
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
      - ["on", deodorant, basket]
      - ["on", razor, basket]
tags: [bathroom, date]
