id: breakfast-unseen-1
category: unseen
scene: scenes/breakfast_messy_2.yaml
memory:
  - scenes/breakfast_mem_1.yaml
  - scenes/breakfast_mem_2.yaml
  - scenes/breakfast_mem_3.yaml
  - scenes/breakfast_mem_4.yaml
today: 2026-12-21
instruction: put the orange away
expect:
  - all:
      - ["on", orange, fruit_bowl]
why: no orange in any memory, but fruit (apples) always goes in the fruit bowl
tags: [breakfast, new-object, category]
