id: lang3-photoset-05
scene: scenes/photo_set.yaml
instruction: grab whichever battery is nearer the memory card and put it next to the camera
expect:
- all: [[beside, battery_1, camera]]
why: battery_1 gap ~0.08 to the card, battery_2 ~0.13
category: closest
tags: [closest, pronoun]
