id: lang2-lab-08
scene: scenes/chem_lab_bench.yaml
instruction: "We're doing inventory after lunch and Dr. Patel wants every bottle in one place, so put all the bottles in the lab tray."
expect:
  - all: [["on", reagent_bottle_1, lab_tray], ["on", reagent_bottle_2, lab_tray], ["on", wash_bottle, lab_tray]]
category: category
why: "bottles = two reagent bottles and the wash bottle; flasks and beakers are not bottles"
tags: [rambler, chem_lab_bench]
