id: lang2-lab-15
scene: scenes/chem_lab_bench.yaml
instruction: "Could you please put the reagent bottle next to the wash bottle?"
expect: []
expect_refusal: true
category: refusal
why: "two identical brown reagent bottles and nothing says which"
tags: [very-polite, chem_lab_bench]
