id: lang2-garden-10
scene: scenes/garden_potting_bench.yaml
instruction: "Put one seedling in the blue pot and the other one next to it."
expect:
  - any:
      - [["on", seedling_1, pot_3], [beside, seedling_2, pot_3]]
      - [["on", seedling_2, pot_3], [beside, seedling_1, pot_3]]
category: pronoun
why: "'it' is the blue pot (next to the potted seedling implies next to the pot too)"
tags: [neutral, garden_potting_bench]
