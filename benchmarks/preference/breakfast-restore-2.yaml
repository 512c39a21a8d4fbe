id: breakfast-restore-2
category: restore
scene: scenes/breakfast_messy_4.yaml
memory:
  - scenes/breakfast_mem_1.yaml
  - scenes/breakfast_mem_2.yaml
  - scenes/breakfast_mem_3.yaml
  - scenes/breakfast_mem_4.yaml
today: 2026-12-21
instruction: put everything back how it goes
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
why: 'the plate was pushed right and forward: cutlery and the rest follow the plate, not their remembered absolute positions'
tags: [breakfast, anchor-moved]
