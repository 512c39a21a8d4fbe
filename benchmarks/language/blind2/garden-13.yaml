id: lang2-garden-13
scene: scenes/garden_potting_bench.yaml
instruction: "First put the small pot behind the blue pot, then put the right-hand seedling in the small pot, and finally put the other seedling in the big pot."
expect:
  - all: [[behind, pot_2, pot_3]]
  - all: [["on", seedling_2, pot_2]]
  - all: [["on", seedling_1, pot_1]]
category: sequence
tags: [neutral, garden_potting_bench]
