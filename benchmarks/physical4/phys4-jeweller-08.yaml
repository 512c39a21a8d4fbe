id: phys4-jeweller-08
scene: scenes/jeweller.yaml
instruction: clear the mat
expect:
  - all: [['off', ring_box_1, bench_mat], ['off', ring_box_2, bench_mat], ['off', loupe, bench_mat]]
category: clear
tags: [clear, tight]
