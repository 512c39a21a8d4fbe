id: lang4-workbench-12
scene: scenes/garage_workbench.yaml
instruction: "the jar at the back, put it in front of the other jar"
expect:
  - all: [["in_front_of", "jar_1", "jar_2"]]
category: reference
tags: [position-reference, pronoun, the-other]
