id: lang4-baking-01
scene: scenes/baker_counter.yaml
instruction: "put all the eggs in the big bowl"
expect:
  - all: [["on", "egg", "bowl_1"]]
category: placement
tags: [plural, comparison, container]
