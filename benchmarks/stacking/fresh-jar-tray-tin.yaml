id: fresh-jar-tray-tin
category: support
scene: scenes/pantry_shelf.yaml
instruction: put the jar on the tray, then stack the red tin on the jar
tags: [fresh, on-support, sequential]
expect:
- all:
  - ['on', jar, tray]
- all:
  - ['on', red_tin, jar]
