id: lang3-photoset-03
scene: scenes/photo_set.yaml
instruction: set the vase just behind the perfume bottle
expect:
- all: [[behind, vase, perfume]]
category: position
tags: [behind]
