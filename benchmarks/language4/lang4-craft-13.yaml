id: lang4-craft-13
scene: scenes/craft_table.yaml
instruction: "put the pom poms together on the tray"
expect:
  - all: [["on", "pompom_1", "tray"], ["on", "pompom_2", "tray"], ["together", "pompom_1", "pompom_2"]]
category: gather
tags: [gather, plural, out-of-container]
