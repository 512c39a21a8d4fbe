id: phys4-post-05
scene: scenes/post.yaml
instruction: put the stamp roll in the dish
expect:
  - all: [['on', stamp_roll, coin_dish]]
category: container
tags: [container]
