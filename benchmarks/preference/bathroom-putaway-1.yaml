id: bathroom-putaway-1
category: put-away
scene: scenes/bathroom_messy_1.yaml
memory:
  - scenes/bathroom_mem_1.yaml
  - scenes/bathroom_mem_2.yaml
  - scenes/bathroom_mem_3.yaml
today: 2026-12-21
instruction: put the soap back
expect:
  - all:
      - ["on", soap, soap_dish]
tags: [bathroom, single-object]
