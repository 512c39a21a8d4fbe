id: phys4-bike-06
scene: scenes/bike.yaml
instruction: put the multitool on top of the inner tube
expect:
  - all: [['on', multitool, inner_tube]]
category: stack
tags: [stack, rubbery]
