id: breakfast-putaway-2
category: put-away
scene: scenes/breakfast_messy_1.yaml
memory:
  - scenes/breakfast_mem_1.yaml
  - scenes/breakfast_mem_2.yaml
  - scenes/breakfast_mem_3.yaml
  - scenes/breakfast_mem_4.yaml
today: 2026-12-21
instruction: put the apples back
expect:
  - all:
      - ["on", apple, fruit_bowl]
why: the green apple is already in the fruit bowl; only the red one needs to move
tags: [breakfast, label-plural]
