id: lang2-garden-11
scene: scenes/garden_potting_bench.yaml
instruction: "The watering can drips everywhere, it's ancient, so keep the seedlings away from it, please."
expect:
  - all: [[far_from, seedling_1, watering_can], [far_from, seedling_2, watering_can]]
category: verb
why: "'keep away from' = far_from for both seedlings (both are 0.12 from the can now)"
tags: [rambler, garden_potting_bench]
