id: phys-container-06
category: container
tags: [move-container, rim-grasp, contents-ride-along]
scene: scenes/fruit_bowls.yaml
instruction: move the blue bowl next to the plate
why: the 15 cm bowl is wider than the 11 cm gripper opening and must be held by its rim; the orange inside travels with it and stays in it
expect:
  - all: [[beside, bowl_blue, plate], ["on", orange, bowl_blue]]
