id: lang3-photoset-07
scene: scenes/photo_set.yaml
instruction: put the lens in the case
expect: []
expect_refusal: true
why: three lenses, none singled out
category: refusal
tags: [ambiguous]
