id: phys3-ramen-4
scene: scenes/ramen_counter.yaml
instruction: put the soup spoon in the big bowl
expect:
- all:
  - ['on', soup_spoon, bowl_big]
category: tight
tags: [cutlery-2cm]
