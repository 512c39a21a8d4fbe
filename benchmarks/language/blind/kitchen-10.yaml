id: kitchen-10
scene: scenes/kitchen_after_shopping.yaml
category: verb
instruction: "careful with the eggs! keep the bread knife well away from them"
expect:
  - all: [[far_from, knife, egg_box]]
why: "\"them\" = the eggs (egg box); move the knife"
tags: [pronoun, chatty]
