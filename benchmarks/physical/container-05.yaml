id: phys-container-05
category: container
tags: [nesting, bowl, rim-grasp]
scene: scenes/fruit_bowls.yaml
instruction: put the small bowl inside the big bowl
why: nesting a 12 cm bowl in a 20 cm one; the bowl is picked by its rim
expect:
  - all: [["on", bowl_small, bowl_big]]
