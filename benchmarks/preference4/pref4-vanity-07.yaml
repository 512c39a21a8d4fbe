id: pref4-vanity-07
scene: scenes/vanity_c1.yaml
memory:
  - scenes/vanity_everyday.yaml
  - scenes/vanity_nightout.yaml
  - scenes/vanity_0409.yaml
today: 2025-04-10
instruction: "set it up like for my sister's wedding"
expect: []
expect_refusal: true
why: "no remembered arrangement is called anything like \"wedding\" (only \"everyday\", \"night out\" and a dated one from 9 April)"
category: preference
tags: [refusal, no-such-memory, named-memory]
