id: lang4-baking-02
scene: scenes/baker_counter.yaml
instruction: "can you nest the small measuring cup inside the big one"
expect:
  - all: [["on", "measuring_cup_2", "measuring_cup_1"]]
category: stacking
tags: [nesting, comparison, pronoun]
