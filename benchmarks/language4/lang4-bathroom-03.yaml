id: lang4-bathroom-03
scene: scenes/bathroom_counter.yaml
instruction: "take the soap off the dish"
expect:
  - all: [["off", "soap", "soap_dish"]]
category: placement
tags: [take-off, terse]
