id: lang3-photoset-09
scene: scenes/photo_set.yaml
instruction: put the tallest lens in the case
expect:
- all: [['on', lens_1, case]]
category: comparative
tags: [superlative, container]
