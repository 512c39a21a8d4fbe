id: lang2-lab-14
scene: scenes/chem_lab_bench.yaml
instruction: "Pick up the glass rod and put it in the big beaker."
expect: []
expect_refusal: true
category: refusal
why: "the rod is 8 mm high (too thin to grasp) and 25 cm long (does not fit inside the beaker)"
tags: [neutral, chem_lab_bench, impossible]
