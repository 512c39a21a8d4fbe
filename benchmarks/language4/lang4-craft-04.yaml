id: lang4-craft-04
scene: scenes/craft_table.yaml
instruction: "take the cup on the far right and put it in front of the red one"
expect:
  - all: [["in_front_of", "cup_3", "cup_2"]]
category: reference
tags: [position-reference, colour, pronoun]
