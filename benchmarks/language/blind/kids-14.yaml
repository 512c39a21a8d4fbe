id: kids-14
scene: scenes/kids_play_table.yaml
category: pronoun
instruction: "put the juice box left of the plate and the sippy cup on its right"
expect:
  - all: [[left_of, juice_box, plate], [right_of, sippy_cup, plate]]
why: "\"its\" = the plate; the sippy cup is already right of the plate and may stay"
tags: [possessive]
