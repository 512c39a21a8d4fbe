id: phys4-jeweller-06
scene: scenes/jeweller.yaml
instruction: stack the red ring box on top of the black one
expect:
  - all: [['on', ring_box_1, ring_box_2]]
category: stack
tags: [stack, ordered, tight]
