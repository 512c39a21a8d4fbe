id: office-09
scene: scenes/home_office.yaml
category: sequence
instruction: "put the stapler on the mouse pad, then put the tape dispenser next to it"
expect:
  - all: [["on", stapler, mouse_pad]]
  - all: [[beside, tape_dispenser, stapler]]
why: "\"it\" = the stapler"
tags: [pronoun]
