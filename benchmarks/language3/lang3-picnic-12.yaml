id: lang3-picnic-12
scene: scenes/picnic.yaml
instruction: put all the fruit in the basket
expect:
- all: [['on', apple, basket], ['on', banana, basket]]
category: category
tags: [category, plural]
