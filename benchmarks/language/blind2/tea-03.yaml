id: lang2-tea-03
scene: scenes/tea_for_guests.yaml
instruction: "Put the gold spoon on the saucer that has nothing on it."
expect:
  - all: [["on", teaspoon_2, saucer_2]]
category: relation-ref
tags: [neutral, tea_for_guests]
