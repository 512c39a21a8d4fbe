id: lang4-baking-03
scene: scenes/baker_counter.yaml
instruction: "Put the butter next to the flour."
expect:
  - all: [["beside", "butter", "flour_bag"]]
category: placement
tags: [polite]
