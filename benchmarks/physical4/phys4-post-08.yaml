id: phys4-post-08
scene: scenes/post.yaml
instruction: put the pen cup on the scale
expect:
  - all: [['on', pen_cup, scale], ['on', pen, pen_cup]]
why: 'the cup carries a pen standing in it: gripped by its wall, the pen should come along and stay in'
category: container
tags: [container, contents]
