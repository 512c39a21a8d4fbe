id: lang2-garden-02
scene: scenes/garden_potting_bench.yaml
instruction: "ugh, fine, just put a seedling in the pot next to the watering can. any seedling, I don't care which."
expect:
  - any:
      - [["on", seedling_1, pot_1]]
      - [["on", seedling_2, pot_1]]
category: relation-ref
why: "the pot next to the watering can is the big terracotta pot_1; 'a seedling' is indefinite, either one is right"
tags: [tired-parent, garden_potting_bench]
