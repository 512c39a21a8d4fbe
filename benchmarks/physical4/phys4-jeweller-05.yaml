id: phys4-jeweller-05
scene: scenes/jeweller.yaml
instruction: put the phone on the mat
expect:
  - all: [['on', phone, bench_mat]]
why: '8 mm thin phone, must be gripped across its 71 mm width'
category: support
tags: [thin, support]
