id: lang2-garden-12
scene: scenes/garden_potting_bench.yaml
instruction: "Would you kindly stack the small pot inside the big one?"
expect:
  - all: [["on", pot_2, pot_1]]
category: verb
tags: [polite, garden_potting_bench]
