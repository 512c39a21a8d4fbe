id: test-no-book-in-basket
category: impossible
scene: scenes/books_and_cans.yaml
instruction: put the book in the basket
tags: [test, container-too-small]
expect: []
expect_refusal: true
