id: test-no-board-on-can
category: impossible
scene: scenes/books_and_cans.yaml
instruction: put the board on top of the can
tags: [test, wide-on-narrow]
expect: []
expect_refusal: true
