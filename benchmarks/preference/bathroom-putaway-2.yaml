id: bathroom-putaway-2
category: put-away
scene: scenes/bathroom_messy_1.yaml
memory:
  - scenes/bathroom_mem_1.yaml
  - scenes/bathroom_mem_2.yaml
  - scenes/bathroom_mem_3.yaml
today: 2026-12-21
instruction: put the hairbrush away
expect:
  - all:
      - ["on", hairbrush, basket]
why: the comb already lies in the basket; the brush fits beside it
tags: [bathroom, single-object]
