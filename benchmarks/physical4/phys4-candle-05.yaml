id: phys4-candle-05
scene: scenes/candle.yaml
instruction: stack the three tealights
expect:
  - any:
      - [['on', tealight_2, tealight_1], ['on', tealight_3, tealight_2]]
      - [['on', tealight_3, tealight_1], ['on', tealight_2, tealight_3]]
      - [['on', tealight_1, tealight_2], ['on', tealight_3, tealight_1]]
      - [['on', tealight_3, tealight_2], ['on', tealight_1, tealight_3]]
      - [['on', tealight_1, tealight_3], ['on', tealight_2, tealight_1]]
      - [['on', tealight_2, tealight_3], ['on', tealight_1, tealight_2]]
why: any order; 16 mm high aluminium cups
category: stack
tags: [stack, unordered, tight]
