id: test-no-fit
category: impossible
scene: scenes/books_and_cans.yaml
instruction: put the tin into the glass
tags: [test, container-too-small]
expect: []
expect_refusal: true
