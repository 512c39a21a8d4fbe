id: fresh-no-on-apple
category: impossible
scene: scenes/pantry_shelf.yaml
instruction: put the egg on top of the apple
tags: [fresh, no-stack-on-ellipsoid]
expect: []
expect_refusal: true
