id: phys3-lab-6
scene: scenes/lab_bench.yaml
instruction: put the smallest beaker on the hot plate too
expect:
- all:
  - ['on', beaker_250, hot_plate]
why: 'the 600 ml beaker sits at the left of the hot plate, leaving 8.5 cm: enough for the 7 cm beaker without moving it'
category: tight
tags: [tight-place]
