id: phys3-ramen-6
scene: scenes/ramen_counter.yaml
instruction: put the front chopsticks next to the white bowl
expect:
- all:
  - [beside, chopsticks_2, bowl_medium]
category: tight
tags: [cutlery-2cm]
