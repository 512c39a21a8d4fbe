id: lang2-garden-01
scene: scenes/garden_potting_bench.yaml
instruction: "trowel in front of watering can."
expect:
  - all: [[in_front_of, trowel, watering_can]]
category: plain
tags: [terse-engineer, garden_potting_bench]
