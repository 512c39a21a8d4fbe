id: kids-10
scene: scenes/kids_play_table.yaml
category: sequence
instruction: "put the duck in the toy box, then put the car on the plate"
expect:
  - all: [["on", rubber_duck, toy_box]]
  - all: [["on", toy_car, plate]]
