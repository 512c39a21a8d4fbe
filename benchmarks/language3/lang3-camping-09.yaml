id: lang3-camping-09
scene: scenes/camping.yaml
instruction: put the headlamp and the matches in the pot, then put the pot on the stove
expect:
- all: [['on', headlamp, pot], ['on', matches, pot]]
- all: [['on', pot, stove], ['on', headlamp, pot], ['on', matches, pot]]
why: second step carries a loaded pot
category: sequence
tags: [sequence]
