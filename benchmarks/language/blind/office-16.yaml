id: office-16
scene: scenes/home_office.yaml
category: verb
instruction: "arrange the mugs so the white one is on the left of the black one"
expect:
  - all: [[left_of, mug_1, mug_2]]
why: "either mug may move"
tags: [one-anaphora, colour]
