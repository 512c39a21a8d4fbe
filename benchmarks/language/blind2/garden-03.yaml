id: lang2-garden-03
scene: scenes/garden_potting_bench.yaml
instruction: "Could you take the tool that's lying just in front of the soil bag and put it next to the watering can?"
expect:
  - all: [[beside, hand_rake, watering_can]]
category: relation-ref
why: "the hand-rake lies right in front of the soil bag; the trowel and shears are further forward (gap over 0.15)"
tags: [polite, garden_potting_bench]
