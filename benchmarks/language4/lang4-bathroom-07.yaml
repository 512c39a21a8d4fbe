id: lang4-bathroom-07
scene: scenes/bathroom_counter.yaml
instruction: "put the hairdryer in the basket"
expect: []
expect_refusal: true
why: "there is no hairdryer on the counter"
category: refusal
tags: [not-on-table]
