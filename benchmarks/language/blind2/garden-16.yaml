id: lang2-garden-16
scene: scenes/garden_potting_bench.yaml
instruction: "Water the seedlings, please."
expect: []
expect_refusal: true
category: refusal
why: "watering is not a placement; nothing in the relations expresses it"
tags: [polite, garden_potting_bench]
