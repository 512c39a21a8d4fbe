id: lang3-photoset-04
scene: scenes/photo_set.yaml
instruction: batteries in the case please
expect:
- all: [['on', battery, case]]
category: plural
tags: [plural, terse]
