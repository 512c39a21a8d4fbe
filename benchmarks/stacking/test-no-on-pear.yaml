id: test-no-on-pear
category: impossible
scene: scenes/books_and_cans.yaml
instruction: put the tin on top of the pear
tags: [test, not-stackable]
expect: []
expect_refusal: true
