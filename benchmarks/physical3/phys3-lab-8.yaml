id: phys3-lab-8
scene: scenes/lab_bench.yaml
instruction: put the marker on the notebook
expect:
- all:
  - ['on', marker, lab_notebook]
category: flat
tags: [onto-flat]
