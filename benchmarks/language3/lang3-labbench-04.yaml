id: lang3-labbench-04
scene: scenes/lab_bench.yaml
instruction: put the pipette by the beakers
expect:
- all: [[beside, pipette, beaker]]
why: by = beside each of the three beakers (lie it along the row in front of them)
category: plural
tags: [plural]
