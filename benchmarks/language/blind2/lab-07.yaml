id: lang2-lab-07
scene: scenes/chem_lab_bench.yaml
instruction: "put the orange goggles next to the blue flask"
expect:
  - all: [[beside, goggles, flask_2]]
category: colour
tags: [child, chem_lab_bench]
