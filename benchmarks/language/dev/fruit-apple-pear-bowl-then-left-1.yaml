id: fruit-apple-pear-bowl-then-left-1
category: sequential
tags: [fruit-apple-pear-bowl-then-left]
scene: ../scenes/fruit.yaml
instruction: put the apple and the pear in the bowl, then move them to the left of
  it
expect:
- all:
  - ['on', apple, bowl]
  - ['on', pear, bowl]
- all:
  - [left_of, apple, bowl]
  - [left_of, pear, bowl]
