id: pref4-art-07
scene: scenes/art_c3.yaml
memory:
  - scenes/art_paintday.yaml
  - scenes/art_tidy.yaml
today: 2025-05-21
instruction: "put the stickers back where they were"
expect: []
expect_refusal: true
why: "the sticker sheet is 1 mm thick: the gripper cannot pick it, so it cannot be put back"
category: preference
tags: [refusal, impossible, unpickable-flat]
