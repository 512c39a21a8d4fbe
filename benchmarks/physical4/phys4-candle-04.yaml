id: phys4-candle-04
scene: scenes/candle.yaml
instruction: put the blue tealight in the gift box
expect:
  - all: [['on', tealight_2, gift_box]]
why: 'the blue tealight sits between two others with 7 mm gaps: grip front to back'
category: tight
tags: [tight, container]
