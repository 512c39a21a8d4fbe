id: phys4-candle-07
scene: scenes/candle.yaml
instruction: put the coaster in the gift box
expect:
  - all: [['on', coaster, gift_box]]
why: '6 mm thin, 100 mm wide cork disc into a 112 mm wide inside'
category: container
tags: [thin, near-limit, container]
