id: lang2-lab-01
scene: scenes/chem_lab_bench.yaml
instruction: "goggles into lab tray."
expect:
  - all: [["on", goggles, lab_tray]]
category: plain
tags: [terse-engineer, chem_lab_bench]
