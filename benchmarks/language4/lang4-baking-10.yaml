id: lang4-baking-10
scene: scenes/baker_counter.yaml
instruction: "Could you put the spatula and the whisk on the board, please?"
expect:
  - all: [["on", "spatula", "board"], ["on", "whisk", "board"]]
category: placement
tags: [polite, plural, conjunction]
