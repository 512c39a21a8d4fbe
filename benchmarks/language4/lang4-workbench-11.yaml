id: lang4-workbench-11
scene: scenes/garage_workbench.yaml
instruction: "ok so um, the knife thing, the box cutter? yeah put that... put it in the toolbox, no actually, just put it behind the tape measure"
expect:
  - all: [["behind", "utility_knife", "tape_measure"]]
category: rambling
tags: [rambling, fillers, self-correction, synonym]
