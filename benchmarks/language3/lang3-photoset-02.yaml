id: lang3-photoset-02
scene: scenes/photo_set.yaml
instruction: pop the lens cap on the tallest lens
expect:
- all: [['on', lens_cap, lens_1]]
category: 'on'
tags: [superlative, stack]
