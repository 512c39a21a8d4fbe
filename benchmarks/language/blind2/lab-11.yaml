id: lang2-lab-11
scene: scenes/chem_lab_bench.yaml
instruction: "Nest the beakers: the small one inside the medium one, and the medium one inside the big one."
expect:
  - all: [["on", beaker_3, beaker_2], ["on", beaker_2, beaker_1]]
category: verb
why: "one step; the small beaker has to come out of the lab tray"
tags: [neutral, chem_lab_bench]
