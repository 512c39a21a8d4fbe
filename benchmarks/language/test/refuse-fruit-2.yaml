id: refuse-fruit-2
category: refusal
tags: [refusal]
scene: ../scenes/fruit.yaml
instruction: put the green fruit next to the banana
why: pear and lime are green
expect: []
expect_refusal: true
