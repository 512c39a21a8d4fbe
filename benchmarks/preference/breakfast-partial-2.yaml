id: breakfast-partial-2
category: partial
scene: scenes/breakfast_messy_6.yaml
memory:
  - scenes/breakfast_mem_1.yaml
  - scenes/breakfast_mem_2.yaml
  - scenes/breakfast_mem_3.yaml
  - scenes/breakfast_mem_4.yaml
today: 2026-12-21
instruction: set the table back like it was
expect:
  - all:
      - ["on", cereal_bowl, plate]
      - [right_of, mug, plate]
      - [left_of, fork, plate]
      - [behind, glass, plate]
      - [behind, butter_dish, plate]
      - ["on", apple, fruit_bowl]
may_move: []
why: knife, spoon and jam jar are missing (rules about them drop out); the teapot was never seen and stays
tags: [breakfast, missing-object, unknown-object]
