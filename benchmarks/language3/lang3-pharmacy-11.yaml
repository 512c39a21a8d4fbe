id: lang3-pharmacy-11
scene: scenes/pharmacy.yaml
instruction: take the white bottle and put it on the tray, then put the small orange one next to it
expect:
- all: [['on', bottle_2, tray]]
- all: [[beside, bottle_3, bottle_2], ['on', bottle_2, tray]]
category: sequence
tags: [sequence, pronoun, comparative]
