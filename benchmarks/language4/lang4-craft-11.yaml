id: lang4-craft-11
scene: scenes/craft_table.yaml
instruction: "ok um so the green crayon, the one lying by itself over there, can you like put it in front of the, uh, the glue stick? no sorry, behind it"
expect:
  - all: [["behind", "crayon_3", "glue_stick"]]
category: rambling
tags: [rambling, fillers, self-correction, colour, pronoun]
