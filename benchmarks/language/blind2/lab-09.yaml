id: lang2-lab-09
scene: scenes/chem_lab_bench.yaml
instruction: "See the brown bottle on the left? Put it in front of the blue flask."
expect:
  - all: [[in_front_of, reagent_bottle_1, flask_2]]
category: pronoun
tags: [neutral, chem_lab_bench]
