id: lang4-bathroom-04
scene: scenes/bathroom_counter.yaml
instruction: "put the red nail polish, no wait, the pink one, in the basket"
expect:
  - all: [["on", "nail_polish_2", "basket"]]
category: reference
tags: [self-correction, colour, pronoun]
