id: phys3-lab-2
scene: scenes/lab_bench.yaml
instruction: stack the petri dishes
expect:
- any:
  - - ['on', petri_2, petri_1]
    - ['on', petri_3, petri_2]
  - - ['on', petri_3, petri_1]
    - ['on', petri_2, petri_3]
  - - ['on', petri_1, petri_2]
    - ['on', petri_3, petri_1]
  - - ['on', petri_3, petri_2]
    - ['on', petri_1, petri_3]
  - - ['on', petri_1, petri_3]
    - ['on', petri_2, petri_1]
  - - ['on', petri_2, petri_3]
    - ['on', petri_1, petri_2]
category: stack-free
tags: [no-order]
