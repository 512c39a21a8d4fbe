id: phys3-tackle-5
scene: scenes/tackle_table.yaml
instruction: put the pliers in the bucket
expect:
- all:
  - ['on', pliers, bait_bucket]
category: container
tags: [long-in-round]
