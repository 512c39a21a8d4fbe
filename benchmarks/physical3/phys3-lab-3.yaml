id: phys3-lab-3
scene: scenes/lab_bench.yaml
instruction: move the phone off the notebook and next to the tip box
expect:
- all:
  - ['off', phone, lab_notebook]
  - [beside, phone, tip_box]
category: flat
tags: ['off', 8mm]
