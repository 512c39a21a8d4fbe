id: pref2-night-10
category: refusal
scene: scenes/nightstand_now_1.yaml
memory: [scenes/nightstand_2026-12-16.yaml, scenes/nightstand_2026-12-20.yaml]
today: 2026-12-21
instruction: set it up the way it was for the party
expect: []
expect_refusal: true
why: "no remembered arrangement is called 'party' (memories: 12-16 and 12-20, unnamed)"
tags: [no-such-memory]
