id: phys-container-02
category: container
tags: [several-in-one, bowl]
scene: scenes/fruit_bowls.yaml
instruction: put the apple, the pear and the lemon in the big bowl
why: three fruits fit side by side in the 20 cm bowl (inner 18.8 cm) if they are arranged in a triangle, not in a row
expect:
  - all: [["on", apple, bowl_big], ["on", pear, bowl_big], ["on", lemon, bowl_big]]
