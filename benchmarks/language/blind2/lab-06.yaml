id: lang2-lab-06
scene: scenes/chem_lab_bench.yaml
instruction: "Put the tallest bottle on the tray."
expect:
  - all: [["on", wash_bottle, lab_tray]]
category: comparison
why: "bottles: two reagent bottles 12 cm, the wash bottle 18 cm (flasks are not bottles, and are shorter anyway)"
tags: [neutral, chem_lab_bench]
