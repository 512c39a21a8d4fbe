id: phys4-bike-08
scene: scenes/bike.yaml
instruction: 'put the tyre lever in the bin, then put the bell next to the bin'
expect:
  - all: [['on', tire_lever, parts_bin]]
  - all: [[beside, bike_bell, parts_bin]]
why: the tyre lever is only 6 mm thick
category: sequence
tags: [sequential, thin, container]
