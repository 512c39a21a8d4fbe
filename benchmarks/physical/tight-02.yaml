id: phys-tight-02
category: tight
tags: [cutlery, boxed-in]
scene: scenes/place_setting.yaml
instruction: the fork goes left of the knife
why: the fork lies between the knife (2.0 cm) and the spoon (2.5 cm); sliding the spoon away first is acceptable, the knife is the reference and stays
may_move: [spoon]
expect:
  - all: [[left_of, fork, knife]]
