id: kids-09
scene: scenes/kids_play_table.yaml
category: category
instruction: "Could you put the drinks on the plate? Thanks!"
expect:
  - all: [["on", juice_box, plate], ["on", sippy_cup, plate]]
why: "drinks = juice box and sippy cup"
tags: [polite]
