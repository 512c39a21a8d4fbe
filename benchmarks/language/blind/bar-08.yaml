id: bar-08
scene: scenes/bar_counter.yaml
category: verb
instruction: "keep the knife well away from the glasses"
expect:
  - all: [[far_from, knife, wine_glass], [far_from, knife, tumbler_1], [far_from, knife, tumbler_2], [far_from, knife, pint_glass]]
why: "far_from every kind of glass; the knife currently lies on the board close to the pint glass and the clear tumbler"
tags: [category]
