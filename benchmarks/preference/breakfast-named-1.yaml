id: breakfast-named-1
category: like-named
scene: scenes/breakfast_messy_1.yaml
memory:
  - scenes/breakfast_mem_1.yaml
  - scenes/breakfast_mem_2.yaml
  - scenes/breakfast_mem_3.yaml
  - scenes/breakfast_mem_4.yaml
today: 2026-12-21
instruction: set the table like sunday brunch
expect:
  - all:
      - [right_of, cereal_bowl, plate]
      - [behind, mug, cereal_bowl]
      - [left_of, fork, plate]
      - [right_of, knife, plate]
      - [right_of, spoon, knife]
      - [behind, glass, plate]
      - [behind, jam_jar, plate]
      - [behind, butter_dish, plate]
      - ["on", apple, fruit_bowl]
      - [left_of, jam_jar, butter_dish]
why: 'brunch: the bowl stands right of the plate with the mug behind it, not on the plate'
tags: [breakfast, name]
