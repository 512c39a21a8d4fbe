id: bar-07
scene: scenes/bar_counter.yaml
category: verb
instruction: "group all the glasses together"
expect:
  - all: [[together, wine_glass, tumbler_1, tumbler_2, pint_glass]]
why: "\"the glasses\" = every kind of glass: wine glass, both tumblers, pint glass"
tags: [category]
