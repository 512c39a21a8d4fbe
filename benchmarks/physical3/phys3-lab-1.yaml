id: phys3-lab-1
scene: scenes/lab_bench.yaml
instruction: put the smallest beaker inside the biggest beaker
expect:
- all:
  - ['on', beaker_250, beaker_1000]
category: container
tags: [round-in-round, tall-in]
