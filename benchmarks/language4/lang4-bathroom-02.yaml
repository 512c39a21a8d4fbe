id: lang4-bathroom-02
scene: scenes/bathroom_counter.yaml
instruction: "Please, you can move the more tall bottle on the tray?"
expect:
  - all: [["on", "bottle_2", "tray"]]
why: "\"the more tall bottle\" is the 22 cm shampoo (the lotion is 15 cm)"
category: reference
tags: [non-native, comparison]
