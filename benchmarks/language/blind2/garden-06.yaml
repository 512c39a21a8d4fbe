id: lang2-garden-06
scene: scenes/garden_potting_bench.yaml
instruction: "If it's not too much trouble, could you please move the smallest pot so it sits beside the blue one? Thank you so much."
expect:
  - all: [[beside, pot_2, pot_3]]
category: comparison
tags: [very-polite, garden_potting_bench]
