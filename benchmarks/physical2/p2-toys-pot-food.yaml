id: p2-toys-pot-food
scene: scenes/toddler_toy_table.yaml
category: container
instruction: "put the carrot and the tomato in the pot"
expect:
  - all: [["on", carrot, toy_pot], ["on", tomato, toy_pot]]
why: "the 12 cm carrot fits along a chord of the pot (15 cm inside) with the tomato beside it"
tags: ["several", "pot"]
