id: lang3-camping-05
scene: scenes/camping.yaml
instruction: put the mugs together next to the pot
expect:
- all: [[together, mug_1, mug_2], [beside, mug, pot]]
category: together
tags: [plural, together]
