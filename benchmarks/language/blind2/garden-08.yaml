id: lang2-garden-08
scene: scenes/garden_potting_bench.yaml
instruction: "My grandmother always said a plant left out of soil is a plant you've murdered, ha. Anyway, pop all the plants into pots, would you?"
expect:
  - any:
      - [["on", seedling_1, pot_1], ["on", seedling_2, pot_1]]
      - [["on", seedling_1, pot_1], ["on", seedling_2, pot_2]]
      - [["on", seedling_1, pot_1], ["on", seedling_2, pot_3]]
      - [["on", seedling_1, pot_2], ["on", seedling_2, pot_1]]
      - [["on", seedling_1, pot_2], ["on", seedling_2, pot_3]]
      - [["on", seedling_1, pot_3], ["on", seedling_2, pot_1]]
      - [["on", seedling_1, pot_3], ["on", seedling_2, pot_2]]
category: category
why: "the plants are the two seedlings; any pot each (only the big pot holds both)"
tags: [rambler, garden_potting_bench]
