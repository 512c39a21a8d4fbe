id: test-can-on-book
category: tower
scene: scenes/books_and_cans.yaml
instruction: put the tin on the book
tags: [test, tower-2]
expect:
- all:
  - ['on', tuna_can, book]
