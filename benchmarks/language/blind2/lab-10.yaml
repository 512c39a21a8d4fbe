id: lang2-lab-10
scene: scenes/chem_lab_bench.yaml
instruction: "Safety first (my old chemistry teacher would have a fit): keep the flasks well away from the Bunsen burner."
expect:
  - all: [[far_from, flask_1, burner], [far_from, flask_2, burner]]
category: verb
why: "flask_2 is already far; the clear flask_1 must move (gap now 0.13)"
tags: [rambler, chem_lab_bench]
