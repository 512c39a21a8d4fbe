id: phys-tight-01
category: tight
tags: [cutlery, far]
scene: scenes/place_setting.yaml
instruction: move the spoon far from the knife
why: the spoon lies 2.5 cm from the fork; the gripper's fingers must fit the gaps
expect:
  - all: [[far_from, spoon, knife]]
