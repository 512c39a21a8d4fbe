id: lang3-camping-08
scene: scenes/camping.yaml
instruction: take the compass off the map and put it in the red mug
expect:
- all: [['on', compass, mug_2]]
category: 'off'
tags: [color, container]
