id: lang2-lab-12
scene: scenes/chem_lab_bench.yaml
instruction: "First take the small beaker out of the tray and put it in front of the Bunsen burner, after that put the blue flask beside it, and finally put the goggles in the tray."
expect:
  - all: [["off", beaker_3, lab_tray], [in_front_of, beaker_3, burner]]
  - all: [[beside, flask_2, beaker_3]]
  - all: [["on", goggles, lab_tray]]
category: sequence
tags: [neutral, chem_lab_bench]
