id: phys3-tackle-6
scene: scenes/tackle_table.yaml
instruction: put the fly box on top of the cooler
expect:
- all:
  - ['on', fly_box, cooler]
category: stack
tags: [onto-box, high]
