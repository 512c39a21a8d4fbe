id: pref4-bath-07
scene: scenes/bath_messy1.yaml
memory:
  - scenes/bath_guests.yaml
  - scenes/bath_daily.yaml
today: 2025-03-11
instruction: "where do the nail clippers go? put them there"
expect: []
expect_refusal: true
why: "nail clippers appear in no remembered arrangement: there is no rule for them, say \"I don't know where the nail clippers belong\""
category: preference
tags: [refusal, no-rule, dont-know, question]
