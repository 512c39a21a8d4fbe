id: lang2-garden-15
scene: scenes/garden_potting_bench.yaml
instruction: "can you put the red seed packet in the little pot"
expect: []
expect_refusal: true
category: refusal
why: "a seed packet is 4 mm thin and cannot be grasped (and 8x12 cm does not fit the small pot)"
tags: [child, garden_potting_bench, impossible]
