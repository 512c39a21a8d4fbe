id: lang3-photoset-01
scene: scenes/photo_set.yaml
instruction: put the tallest lens next to the camera
expect:
- all: [[beside, lens_1, camera]]
category: comparative
tags: [superlative]
