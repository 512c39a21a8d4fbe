id: kids-06
scene: scenes/kids_play_table.yaml
category: relation-ref
instruction: "put the play-doh next to the car on the plate"
expect:
  - all: [["on", playdoh_2, plate]]
why: "the pink tub is 3 cm from the car, the yellow one ~18 cm; \"on the plate\" is the goal, not part of the reference"
