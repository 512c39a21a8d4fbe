id: pref4-vanity-06
scene: scenes/vanity_c1.yaml
memory:
  - scenes/vanity_everyday.yaml
  - scenes/vanity_nightout.yaml
  - scenes/vanity_0409.yaml
today: 2025-04-10
instruction: "put the lipstick back"
expect: []
expect_refusal: true
why: "three lipsticks are out of place (red lipstick_1, nude lipstick_3, new plum lipstick_4) and nothing says which one: ambiguous, name them"
category: preference
tags: [refusal, ambiguous, singular-reference]
