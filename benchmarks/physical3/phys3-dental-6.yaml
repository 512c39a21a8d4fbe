id: phys3-dental-6
scene: scenes/dental_tray.yaml
instruction: put the kidney dish on the glove box
expect:
- all:
  - ['on', kidney_dish, glove_box]
why: 'kidney dish is 12 cm across: held by its wall'
category: container
tags: [rim, oval]
