id: pref2-craft-13
category: refusal
scene: scenes/craft_now_1.yaml
instruction: put my craft things back where they belong
expect: []
expect_refusal: true
why: "no remembered arrangement of this desk: nothing says where anything belongs"
tags: [no-memory]
