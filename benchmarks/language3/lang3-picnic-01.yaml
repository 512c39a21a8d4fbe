id: lang3-picnic-01
scene: scenes/picnic.yaml
instruction: put the green apple in the basket
expect:
- all: [['on', apple_3, basket]]
category: attribute
tags: [color]
