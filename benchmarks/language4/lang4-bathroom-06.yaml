id: lang4-bathroom-06
scene: scenes/bathroom_counter.yaml
instruction: "put the nail polish on the soap dish"
expect: []
expect_refusal: true
why: "two nail polishes (red on the tray, pink on the counter); nothing says which"
category: refusal
tags: [ambiguous]
