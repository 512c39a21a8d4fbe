id: breakfast-norule-2
category: no-rule
scene: scenes/breakfast_messy_3.yaml
memory:
  - scenes/breakfast_mem_1.yaml
  - scenes/breakfast_mem_2.yaml
  - scenes/breakfast_mem_3.yaml
  - scenes/breakfast_mem_4.yaml
today: 2026-12-21
instruction: put the breakfast things back where they go
expect:
  - all:
      - ["on", cereal_bowl, plate]
      - [right_of, mug, plate]
      - [left_of, fork, plate]
      - [right_of, knife, plate]
      - [right_of, spoon, knife]
      - [behind, glass, plate]
      - [behind, jam_jar, plate]
      - [behind, butter_dish, plate]
      - ["on", apple, fruit_bowl]
      - [left_of, butter_dish, jam_jar]
may_move: []
why: 'the toy car is not a breakfast thing and has no remembered place: it stays on the plate'
tags: [breakfast, unknown-object]
