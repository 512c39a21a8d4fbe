id: bathroom-named-1
category: like-named
scene: scenes/bathroom_messy_1.yaml
memory:
  - scenes/bathroom_mem_1.yaml
  - scenes/bathroom_mem_2.yaml
  - scenes/bathroom_mem_3.yaml
today: 2026-12-21
instruction: we have guests coming, set it up like last time we had guests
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
why: 'the memory named "guests coming" (2026-12-12): razor and deodorant go in the basket'
tags: [bathroom, name]
