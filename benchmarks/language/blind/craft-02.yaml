id: craft-02
scene: scenes/craft_table.yaml
category: verb
instruction: "Tidy the balls of yarn into the basket."
expect:
  - all: [["on", "ball of yarn", basket]]
why: "\"tidy X into Y\" = every ball of yarn (all three) in the basket"
tags: [multi-word, plural]
