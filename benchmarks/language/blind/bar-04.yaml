id: bar-04
scene: scenes/bar_counter.yaml
category: category
instruction: "Put all the drinks on the tray please."
expect:
  - all: [["on", beer_bottle, tray], ["on", soda_can, tray], ["on", tonic_can, tray]]
why: "drinks = the beer bottle and both cans; the (empty) shaker and the glasses are not drinks"
tags: [polite]
