id: phys3-lab-9
scene: scenes/lab_bench.yaml
instruction: take the beaker off the hot plate
expect:
- all:
  - ['off', beaker_600, hot_plate]
category: flat
tags: ['off', raised]
