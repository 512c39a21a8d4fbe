id: pref2-hall-14
category: refusal
scene: scenes/hallway_now_1.yaml
memory: [scenes/hallway_2026-12-14.yaml, scenes/hallway_guests.yaml]
today: 2026-12-21
instruction: like yesterday please
expect: []
expect_refusal: true
why: "today is 2026-12-21 and there is no memory from 2026-12-20 (only 12-14 and 12-19)"
tags: [no-such-memory]
