id: lang3-camping-02
scene: scenes/camping.yaml
instruction: put the pot on the stove
expect:
- all: [['on', pot, stove]]
category: 'on'
tags: [simple]
