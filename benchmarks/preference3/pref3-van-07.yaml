id: pref3-van-07
scene: scenes/van_now_3.yaml
instruction: put the mirror back where it was
memory: [scenes/van_mem_everyday.yaml, scenes/van_mem_nightout.yaml]
today: 2026-12-21
expect: []
expect_refusal: true
why: 'the standing mirror is 35 x 12 cm, 3 kg, no side under 10.5 cm and no rim: the RG2 cannot pick it'
category: refusal
tags: [impossible]
