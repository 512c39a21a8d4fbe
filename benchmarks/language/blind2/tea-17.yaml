id: lang2-tea-17
scene: scenes/tea_for_guests.yaml
instruction: "Put the spoon next to the muffin."
expect: []
expect_refusal: true
category: refusal
why: "two teaspoons and nothing says which"
tags: [neutral, tea_for_guests]
