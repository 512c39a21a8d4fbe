id: lang4-baking-12
scene: scenes/baker_counter.yaml
instruction: "grab the brown egg that's in the small bowl and put it next to the other brown one"
expect:
  - all: [["beside", "egg_1", "egg_2"]]
category: reference
tags: [relation-reference, colour, pronoun, the-other]
