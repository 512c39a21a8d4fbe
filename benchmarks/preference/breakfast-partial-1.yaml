id: breakfast-partial-1
category: partial
scene: scenes/breakfast_messy_5.yaml
memory:
  - scenes/breakfast_mem_1.yaml
  - scenes/breakfast_mem_2.yaml
  - scenes/breakfast_mem_3.yaml
  - scenes/breakfast_mem_4.yaml
today: 2026-12-21
instruction: tidy up the table
expect:
  - all:
      - ["on", cereal_bowl, plate]
      - [right_of, mug, plate]
      - [left_of, fork, plate]
      - [right_of, knife, plate]
      - [right_of, spoon, knife]
      - [behind, jam_jar, plate]
      - [behind, butter_dish, plate]
      - ["on", apple, fruit_bowl]
      - [left_of, butter_dish, jam_jar]
may_move: []
why: glass and green apple are gone; the new yellow apple goes in the fruit bowl like apples do; the cereal box has no remembered place and stays
tags: [breakfast, missing-object, new-object, unknown-object]
