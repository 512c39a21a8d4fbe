id: pref2-dine-10
category: refusal
scene: scenes/dining_now_1.yaml
memory: [scenes/dining_2026-12-13.yaml, scenes/dining_date_night.yaml, scenes/dining_2026-12-20.yaml]
today: 2026-12-21
instruction: put the shaker back
expect: []
expect_refusal: true
why: "'the shaker' fits both the salt shaker and the pepper shaker, both out of place"
tags: [ambiguous]
