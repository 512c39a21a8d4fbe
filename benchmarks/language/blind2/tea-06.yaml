id: lang2-tea-06
scene: scenes/tea_for_guests.yaml
instruction: "Take the spoon that's further from the cake plate and put it next to the blue cup."
expect:
  - all: [[beside, teaspoon_2, cup_3]]
category: comparison
why: "the gold spoon is further from the cake plate"
tags: [neutral, tea_for_guests]
