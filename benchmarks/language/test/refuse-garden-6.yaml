id: refuse-garden-6
category: refusal
tags: [refusal]
scene: ../scenes/garden.yaml
instruction: never move the garlic near the onion
why: negation
expect: []
expect_refusal: true
