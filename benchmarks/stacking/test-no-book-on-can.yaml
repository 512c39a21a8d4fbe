id: test-no-book-on-can
category: impossible
scene: scenes/books_and_cans.yaml
instruction: put the book on the can
tags: [test, wide-on-narrow]
expect: []
expect_refusal: true
