id: lang4-craft-06
scene: scenes/craft_table.yaml
instruction: "first move the glue stick onto the paper, then put the scissors next to it"
expect:
  - all: [["on", "glue_stick", "paper"]]
  - all: [["beside", "scissors", "glue_stick"]]
category: sequence
tags: [sequence, pronoun, thin-support]
