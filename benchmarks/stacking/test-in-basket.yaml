id: test-in-basket
category: container
scene: scenes/books_and_cans.yaml
instruction: put the pear into the basket
tags: [test, container]
expect:
- all:
  - ['on', pear, basket]
