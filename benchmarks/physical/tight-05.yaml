id: phys-tight-05
category: tight
tags: [cutlery, place-setting, several-relations]
scene: scenes/place_setting.yaml
instruction: set the fork to the left of the plate and the knife and spoon to its right
why: all three start packed together in front of the plate; the fork is boxed in between knife and spoon
expect:
  - all: [[left_of, fork, plate], [right_of, knife, plate], [right_of, spoon, plate]]
