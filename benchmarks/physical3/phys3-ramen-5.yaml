id: phys3-ramen-5
scene: scenes/ramen_counter.yaml
instruction: put the chopstick rest on the menu
expect:
- all:
  - ['on', chopstick_rest, menu_card]
category: flat
tags: [onto-thin]
