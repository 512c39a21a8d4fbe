id: phys4-post-04
scene: scenes/post.yaml
instruction: put the wallet on the scale
expect:
  - all: [['on', wallet, scale]]
why: '10 mm thin leather wallet, gripped across its 90 mm width'
category: support
tags: [thin, support]
