id: phys3-lab-4
scene: scenes/lab_bench.yaml
instruction: put the tip box on the notebook
expect:
- all:
  - ['on', tip_box, lab_notebook]
why: 'the phone stays: the front part of the notebook (12 cm deep) takes the tip box'
category: flat
tags: [onto-flat, tight-place]
