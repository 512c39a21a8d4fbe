id: lang3-picnic-14
scene: scenes/picnic.yaml
instruction: put all the fruit in the basket except the green apple
expect:
- all: [['on', apple_1, basket], ['on', apple_2, basket], ['on', banana, basket]]
why: apple_3 (green) must stay where it is
category: negation
tags: [negation, category]
