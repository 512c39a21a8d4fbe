id: lang3-camping-03
scene: scenes/camping.yaml
instruction: put one of the cans in the pot
expect:
- any: [[['on', can_1, pot]], [['on', can_2, pot]]]
category: count
tags: [count]
