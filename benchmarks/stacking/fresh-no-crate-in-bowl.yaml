id: fresh-no-crate-in-bowl
category: impossible
scene: scenes/pantry_shelf.yaml
instruction: put the crate in the bowl
tags: [fresh, container-too-small]
expect: []
expect_refusal: true
