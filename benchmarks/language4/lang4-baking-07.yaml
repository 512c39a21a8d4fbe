id: lang4-baking-07
scene: scenes/baker_counter.yaml
instruction: "first put the butter in the big bowl, then put the spatula on the board"
expect:
  - all: [["on", "butter", "bowl_1"]]
  - all: [["on", "spatula", "board"]]
category: sequence
tags: [sequence, comparison]
