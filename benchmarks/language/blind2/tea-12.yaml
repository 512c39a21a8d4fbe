id: lang2-tea-12
scene: scenes/tea_for_guests.yaml
instruction: "Group the three cups."
expect:
  - all: [[together, cup_1, cup_2, cup_3]]
category: verb
why: "moving only cup_2 is enough; cup_1 may stay on its saucer"
tags: [terse-engineer, tea_for_guests]
