id: phys3-lab-7
scene: scenes/lab_bench.yaml
instruction: put the sample tin in the ice bucket, then put the marker next to the ice bucket
expect:
- all:
  - ['on', sample_tin, ice_bucket]
- all:
  - [beside, marker, ice_bucket]
category: container
tags: [sequence]
