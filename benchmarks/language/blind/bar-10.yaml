id: bar-10
scene: scenes/bar_counter.yaml
category: sequence
instruction: "Take the knife off the cutting board, then put the lime on the tray."
expect:
  - all: [["off", knife, cutting_board]]
  - all: [["on", lime, tray]]
