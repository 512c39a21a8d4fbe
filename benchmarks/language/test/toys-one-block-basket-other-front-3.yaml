id: toys-one-block-basket-other-front-3
category: multiple
tags: [toys-one-block-basket-other-front]
scene: ../scenes/toys.yaml
instruction: one block goes in the basket and the other block in front of the basket
expect:
- any:
  - - ['on', block_1, basket]
    - [in_front_of, block_2, basket]
  - - ['on', block_2, basket]
    - [in_front_of, block_1, basket]
