id: lang4-baking-08
scene: scenes/baker_counter.yaml
instruction: "gather the eggs together on the board"
expect:
  - all: [["on", "egg", "board"], ["together", "egg_1", "egg_2", "egg_3"]]
category: gather
tags: [gather, plural]
