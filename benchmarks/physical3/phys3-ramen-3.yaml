id: phys3-ramen-3
scene: scenes/ramen_counter.yaml
instruction: put the tea cup and the sauce dish on the tray
expect:
- all:
  - ['on', tea_cup, serving_tray]
  - ['on', sauce_dish, serving_tray]
why: a 9.6 cm strip at the front of the tray takes both; chopsticks and spoon stay
category: pack
tags: [tight-place]
