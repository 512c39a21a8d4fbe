id: phys4-bike-04
scene: scenes/bike.yaml
instruction: take the cassette and the multitool off the tray
expect:
  - all: [['off', cassette, parts_tray], ['off', multitool, parts_tray]]
why: the cassette is 104 mm across and greasy (friction 0.15)
category: clear
tags: [clear, near-limit, slippery]
