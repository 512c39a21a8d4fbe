id: bar-15
scene: scenes/bar_counter.yaml
category: sequence
instruction: "first move the wine glass onto the tray, then put the pint glass next to it"
expect:
  - all: [["on", wine_glass, tray]]
  - all: [[beside, pint_glass, wine_glass]]
why: "\"it\" = the wine glass (now on the tray)"
tags: [pronoun]
