id: kids-16
scene: scenes/kids_play_table.yaml
category: relation-ref
instruction: "take the block that's on the plate and stack it on the blue one"
expect:
  - all: [["on", block_1, block_2]]
why: "the small red block sits on the plate; \"the blue one\" = the blue block"
tags: [one-anaphora, stack]
