id: lang3-photoset-08
scene: scenes/photo_set.yaml
instruction: take the perfume off the reflector, then put the camera on it
expect:
- all: [['off', perfume, reflector]]
- all: [['on', camera, reflector], ['off', perfume, reflector]]
category: sequence
tags: [sequence, pronoun]
