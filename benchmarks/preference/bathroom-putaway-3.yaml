id: bathroom-putaway-3
category: put-away
scene: scenes/bathroom_messy_1.yaml
memory:
  - scenes/bathroom_mem_1.yaml
  - scenes/bathroom_mem_2.yaml
  - scenes/bathroom_mem_3.yaml
today: 2026-12-21
instruction: put the perfume and the lotion back
expect:
  - all:
      - ["on", perfume, tray]
      - ["on", lotion, tray]
why: the deodorant (also a tray item) is not asked for and stays
tags: [bathroom, two-objects]
