id: lang2-lab-05
scene: scenes/chem_lab_bench.yaml
instruction: "Could you please put the medium-sized beaker in the lab tray?"
expect:
  - all: [["on", beaker_2, lab_tray]]
category: comparison
tags: [very-polite, chem_lab_bench]
