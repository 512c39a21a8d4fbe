id: lang2-lab-02
scene: scenes/chem_lab_bench.yaml
instruction: "Take the beaker that's in the tray and put it in front of the Bunsen burner."
expect:
  - all: [["off", beaker_3, lab_tray], [in_front_of, beaker_3, burner]]
category: relation-ref
why: "the beaker in the tray is the small beaker_3"
tags: [neutral, chem_lab_bench]
