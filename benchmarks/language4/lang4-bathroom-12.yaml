id: lang4-bathroom-12
scene: scenes/bathroom_counter.yaml
instruction: "put the soap in the basket, then move the empty soap dish onto the tray"
expect:
  - all: [["on", "soap", "basket"]]
  - all: [["on", "soap_dish", "tray"]]
category: sequence
tags: [sequence, description]
