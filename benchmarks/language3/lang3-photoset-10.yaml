id: lang3-photoset-10
scene: scenes/photo_set.yaml
instruction: move the camera so its to the right of the vase
expect:
- all: [[right_of, camera, vase]]
category: position
tags: [typo]
