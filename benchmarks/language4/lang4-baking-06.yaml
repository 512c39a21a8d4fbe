id: lang4-baking-06
scene: scenes/baker_counter.yaml
instruction: "put the white egg in the bigger measuring cup"
expect:
  - all: [["on", "egg_3", "measuring_cup_1"]]
category: reference
tags: [comparison, colour, container]
