id: lang2-garden-14
scene: scenes/garden_potting_bench.yaml
instruction: "Put the seedling in the blue pot."
expect: []
expect_refusal: true
category: refusal
why: "two identical seedlings and nothing says which one"
tags: [neutral, garden_potting_bench]
