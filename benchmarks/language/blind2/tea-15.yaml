id: lang2-tea-15
scene: scenes/tea_for_guests.yaml
instruction: "Pour everyone a cup of tea."
expect: []
expect_refusal: true
category: refusal
why: "pouring is not a placement"
tags: [neutral, tea_for_guests]
