id: lang3-photoset-06
scene: scenes/photo_set.yaml
instruction: line up the lenses from shortest on the left to tallest on the right
expect:
- all: [[left_of, lens_3, lens_2], [left_of, lens_2, lens_1]]
category: line_up
tags: [line_up, comparative]
