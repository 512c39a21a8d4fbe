id: lang2-garden-09
scene: scenes/garden_potting_bench.yaml
instruction: "See the blue pot? Move it behind the seedling on the right."
expect:
  - all: [[behind, pot_3, seedling_2]]
category: pronoun
why: "'it' = the blue pot; the seedling on the right is seedling_2"
tags: [neutral, garden_potting_bench]
