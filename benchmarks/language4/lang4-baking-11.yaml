id: lang4-baking-11
scene: scenes/baker_counter.yaml
instruction: "pls put da small cup in2 da big bowl"
expect:
  - all: [["on", "measuring_cup_2", "bowl_1"]]
why: "\"cup\" here can only be a measuring cup; the small one"
category: placement
tags: [text-speak, comparison, partial-label]
