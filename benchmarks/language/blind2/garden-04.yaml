id: lang2-garden-04
scene: scenes/garden_potting_bench.yaml
instruction: "robot put the tool thats most at the front next to the pink gloves!!"
expect:
  - all: [[beside, shears, gloves]]
category: position-ref
why: "frontmost tool is the pruning shears (y -0.235)"
tags: [child, garden_potting_bench]
