id: phys4-bike-09
scene: scenes/bike.yaml
instruction: put the water bottle on the tray
expect:
  - all: [['on', water_bottle, parts_tray]]
why: 'full bottle, 0.65 kg, 220 mm tall: the tray has a free corner beside the cassette and multitool'
category: support
tags: [support, heavy]
