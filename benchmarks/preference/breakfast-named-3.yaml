id: breakfast-named-3
category: like-named
scene: scenes/breakfast_messy_1.yaml
memory:
  - scenes/breakfast_mem_1.yaml
  - scenes/breakfast_mem_2.yaml
  - scenes/breakfast_mem_3.yaml
  - scenes/breakfast_mem_4.yaml
today: 2026-12-21
instruction: set it like on 2026-12-18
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
      - [left_of, jam_jar, butter_dish]
why: on 12-18 the jam jar stood left of the butter dish (it is the other way round in the newer memory)
tags: [breakfast, date]
