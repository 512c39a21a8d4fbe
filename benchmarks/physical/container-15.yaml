id: phys-container-15
category: container
tags: [container-in-container, rim-grasp, box, basket]
scene: scenes/pantry_counter.yaml
instruction: put the square box in the basket
why: the 15 cm box is wider than the gripper and is held by its wall; it fits the 25 x 18 cm basket (23.8 x 16.8 inside)
expect:
  - all: [["on", box, basket]]
