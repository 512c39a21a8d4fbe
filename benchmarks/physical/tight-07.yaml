id: phys-tight-07
category: tight
tags: [cutlery, support, side-by-side]
scene: scenes/place_setting.yaml
instruction: put the fork and the spoon on the plate, side by side
expect:
  - all: [["on", fork, plate], ["on", spoon, plate], [beside, fork, spoon]]
