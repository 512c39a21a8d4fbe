id: kids-partial-2
category: partial
scene: scenes/kids_messy_4.yaml
memory:
  - scenes/kids_mem_1.yaml
  - scenes/kids_mem_2.yaml
  - scenes/kids_mem_3.yaml
today: 2026-12-21
instruction: put the dinosaurs back
expect:
  - all:
      - [in_front_of, dinosaur, basket]
      - [together, dino_1, dino_3]
why: only the green dinosaur is remembered; the blue one is new and lines up with it
tags: [kids_table, missing-object, new-object]
