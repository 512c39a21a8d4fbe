id: lang2-lab-03
scene: scenes/chem_lab_bench.yaml
instruction: "The reagent bottle on right side, put left of wash bottle, please."
expect:
  - all: [[left_of, reagent_bottle_2, wash_bottle]]
category: position-ref
why: "the right one of the two brown reagent bottles"
tags: [non-native, chem_lab_bench]
