id: lang3-picnic-10
scene: scenes/picnic.yaml
instruction: pour some of the lemonade into the red cup
expect: []
expect_refusal: true
why: pouring is not a placement relation
category: refusal
tags: [outside_relations]
