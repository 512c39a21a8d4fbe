id: test-mixed
category: mixed
scene: scenes/books_and_cans.yaml
instruction: put the can to the right of the book, then put the pear in the basket
tags: [test, 2d, sequential]
expect:
- all:
  - [right_of, can, book]
- all:
  - ['on', pear, basket]
