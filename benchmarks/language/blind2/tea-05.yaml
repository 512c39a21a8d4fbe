id: lang2-tea-05
scene: scenes/tea_for_guests.yaml
instruction: "left-hand spoon onto cake plate."
expect:
  - all: [["on", teaspoon_1, cake_plate]]
category: position-ref
why: "left-hand spoon is the silver teaspoon_1; the muffin stays on the plate"
tags: [terse-engineer, tea_for_guests]
