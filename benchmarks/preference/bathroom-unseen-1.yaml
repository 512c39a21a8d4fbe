id: bathroom-unseen-1
category: unseen
scene: scenes/bathroom_messy_2.yaml
memory:
  - scenes/bathroom_mem_1.yaml
  - scenes/bathroom_mem_2.yaml
  - scenes/bathroom_mem_3.yaml
today: 2026-12-21
instruction: put the purple lotion away
expect:
  - all:
      - ["on", lotion_2, tray]
why: this lotion bottle was never seen; the other lotion always stands on the tray, and there is room at its right end
tags: [bathroom, new-object]
