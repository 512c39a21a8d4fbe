id: lang3-picnic-03
scene: scenes/picnic.yaml
instruction: grab the sandwich off the plate and stick it in the basket
expect:
- all: [['on', sandwich, basket], ['off', sandwich, plate]]
category: 'off'
tags: [pronoun]
