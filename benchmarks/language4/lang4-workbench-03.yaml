id: lang4-workbench-03
scene: scenes/garage_workbench.yaml
instruction: "Put the smaller screwdriver next to the bigger one"
expect:
  - all: [["beside", "screwdriver_2", "screwdriver_1"]]
category: reference
tags: [comparison, pronoun]
