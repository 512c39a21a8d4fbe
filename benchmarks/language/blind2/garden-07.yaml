id: lang2-garden-07
scene: scenes/garden_potting_bench.yaml
instruction: "Please put orange tool near to blue pot."
expect:
  - all: [[near, hand_rake, pot_3]]
category: colour
why: "the orange tool is the hand-rake; 'near to' = near"
tags: [non-native, garden_potting_bench]
