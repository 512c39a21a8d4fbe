id: phys3-dental-4
scene: scenes/dental_tray.yaml
instruction: put the cotton roll box on top of the glove box
expect:
- all:
  - ['on', cotton_box, glove_box]
category: stack
tags: [onto-box]
