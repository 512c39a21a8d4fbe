id: refuse-garden-2
category: refusal
tags: [refusal]
scene: ../scenes/garden.yaml
instruction: put the onion 3 inches in front of the pepper
why: distances are not SPEC relations
expect: []
expect_refusal: true
