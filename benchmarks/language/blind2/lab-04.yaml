id: lang2-lab-04
scene: scenes/chem_lab_bench.yaml
instruction: "Put the flask on the right next to the Bunsen burner."
expect:
  - all: [[beside, flask_2, burner]]
category: position-ref
why: "of the two flasks the blue flask_2 is on the right"
tags: [neutral, chem_lab_bench]
