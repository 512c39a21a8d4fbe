id: lang2-garden-05
scene: scenes/garden_potting_bench.yaml
instruction: "Put the rightmost seedling into the leftmost pot."
expect:
  - all: [["on", seedling_2, pot_2]]
category: position-ref
why: "rightmost seedling is seedling_2; leftmost pot is the small terracotta pot_2"
tags: [neutral, garden_potting_bench]
