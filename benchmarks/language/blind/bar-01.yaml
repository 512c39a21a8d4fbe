id: bar-01
scene: scenes/bar_counter.yaml
category: plain
instruction: "put the cocktail shaker on the tray"
expect:
  - all: [["on", cocktail_shaker, tray]]
tags: [short]
