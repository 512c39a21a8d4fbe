id: kids-11
scene: scenes/kids_play_table.yaml
category: colour
instruction: "put the yellow play-doh next to the pink one"
expect:
  - all: [[beside, playdoh_1, playdoh_2]]
tags: [one-anaphora]
