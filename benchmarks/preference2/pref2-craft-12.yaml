id: pref2-craft-12
category: refusal
scene: scenes/craft_now_1.yaml
memory: [scenes/craft_2026-12-12.yaml, scenes/craft_2026-12-20.yaml]
today: 2026-12-21
instruction: put the pen back
expect: []
expect_refusal: true
why: "two pens (black pen_1, blue pen_2) are both out of the tray; 'the pen' does not say which"
tags: [ambiguous]
