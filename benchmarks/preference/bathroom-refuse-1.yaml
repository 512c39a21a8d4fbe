id: bathroom-refuse-1
category: refusal
scene: scenes/bathroom_messy_1.yaml
memory: []
today: 2026-12-21
instruction: put everything back where it was
expect_refusal: true
expect: []
why: 'nothing about this counter is remembered: there is no "where it was"'
tags: [bathroom]
