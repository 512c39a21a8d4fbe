id: phys3-lab-5
scene: scenes/lab_bench.yaml
instruction: stand the flask in the ice bucket
expect:
- all:
  - ['on', flask, ice_bucket]
category: tall-in
tags: [round-in-square]
