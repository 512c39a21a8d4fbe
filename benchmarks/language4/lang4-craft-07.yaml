id: lang4-craft-07
scene: scenes/craft_table.yaml
instruction: "could you drop the pom pom that's on the tray into the red cup?"
expect:
  - all: [["on", "pompom_1", "cup_2"]]
category: reference
tags: [relation-reference, colour, polite, container]
