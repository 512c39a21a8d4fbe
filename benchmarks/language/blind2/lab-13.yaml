id: lang2-lab-13
scene: scenes/chem_lab_bench.yaml
instruction: "Line up the reagent bottles beside the wash bottle."
expect:
  - all: [[beside, reagent_bottle_1, wash_bottle], [beside, reagent_bottle_2, wash_bottle], [together, reagent_bottle_1, reagent_bottle_2, wash_bottle]]
category: verb
why: "a row is not a relation: each bottle beside the wash bottle, the three together"
tags: [terse-engineer, chem_lab_bench]
