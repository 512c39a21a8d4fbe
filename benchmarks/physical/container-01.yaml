id: phys-container-01
category: container
tags: [round-in-round, bowl]
scene: scenes/fruit_bowls.yaml
instruction: put the apple in the small bowl
why: an 8 cm apple fits the 12 cm bowl only when round is tested as round (its 8 cm square footprint has an 11.3 cm diagonal, the inner circle is 11.2 cm)
expect:
  - all: [["on", apple, bowl_small]]
